#pragma once
// The campaign's random numbers: splitmix64, so that a seed draws the same scenes with every
// compiler and standard library (the standard distributions are not specified bit for bit).

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace vgr::campaign {

class CampaignRandom {
  public:
    explicit CampaignRandom(std::uint64_t seed) : state_(seed) {}

    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    // In [0, 1).
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
    // In [lo, hi], both included.
    int integer(int lo, int hi) {
        return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
    }
    bool chance(double p) { return unit() < p; }
    double angleRad() { return uniform(-std::numbers::pi, std::numbers::pi); }
    template <typename T>
    const T& pick(const std::vector<T>& v) {
        return v[static_cast<std::size_t>(integer(0, static_cast<int>(v.size()) - 1))];
    }

  private:
    std::uint64_t state_;
};

// One stream per (campaign seed, scene index): scenes do not shift when the count changes.
inline std::uint64_t sceneStreamSeed(std::uint64_t campaignSeed, int index) {
    CampaignRandom mix(campaignSeed ^
                       (0x5851f42d4c957f2dULL * static_cast<std::uint64_t>(index + 1)));
    mix.next();
    return mix.next();
}

}  // namespace vgr::campaign
