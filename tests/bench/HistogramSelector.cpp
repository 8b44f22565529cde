#include "tests/bench/HistogramSelector.h"

#include <algorithm>
#include <bit>

namespace vgr::bench {

namespace {

// Sign, exponent and the top three mantissa bits: 2048 bins for the non-negative floats, about
// eight per octave, so a bin holds a small share of any spread of distances.
constexpr int kShift = 20;
constexpr std::uint32_t kBins = 1u << (31 - kShift);  // the sign bit is zero

}  // namespace

float HistogramSelector::kth(const std::vector<float>& values, std::size_t k) {
    histogram_.assign(kBins, 0);
    bool plain = true;
    for (float v : values) {
        const std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
        if (bits > 0x7f800000u) {  // negative (sign bit) or NaN: not a distance
            plain = false;
            break;
        }
        ++histogram_[bits >> kShift];
    }
    if (!plain) {
        bin_ = values;
        std::nth_element(bin_.begin(), bin_.begin() + static_cast<std::ptrdiff_t>(k), bin_.end());
        return bin_[k];
    }
    std::uint32_t bin = 0;
    std::size_t below = 0;
    while (below + histogram_[bin] <= k) below += histogram_[bin++];
    bin_.clear();
    for (float v : values)
        if ((std::bit_cast<std::uint32_t>(v) >> kShift) == bin) bin_.push_back(v);
    const std::size_t rank = k - below;
    std::nth_element(bin_.begin(), bin_.begin() + static_cast<std::ptrdiff_t>(rank), bin_.end());
    return bin_[rank];
}

}  // namespace vgr::bench
