#pragma once
// Timing samples of one benchmark row and their summary: median, mean and 99th percentile,
// with the number of samples beside them. A row with no samples has no figures (not zeros).

#include <nlohmann/json.hpp>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace vgr::bench {

struct TimingSummary {
    int samples = 0;
    double p10Ms = 0.0;  // the fast end, least touched by the machine's other load
    double medianMs = 0.0;
    double meanMs = 0.0;
    double p99Ms = 0.0;  // nearest rank; with fewer than 100 samples it is the maximum
    double maxMs = 0.0;
};

class TimingSamples {
  public:
    void add(double ms) { ms_.push_back(ms); }
    int count() const { return static_cast<int>(ms_.size()); }
    std::optional<TimingSummary> summary() const;

  private:
    std::vector<double> ms_;
};

// Wall time of `run()` in milliseconds, on the steady clock.
template <typename F>
double timeMs(F&& run) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// {"n", "p10_ms", "median_ms", "mean_ms", "p99_ms", "max_ms"}, or null when nothing was measured.
nlohmann::json toJson(const std::optional<TimingSummary>& s);

}  // namespace vgr::bench
