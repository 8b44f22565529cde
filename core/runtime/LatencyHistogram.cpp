#include "core/runtime/LatencyHistogram.h"

#include <algorithm>
#include <cmath>

namespace vgr {

LatencyHistogram::LatencyHistogram(double binMs, double rangeMs)
    : binMs_(binMs), bins_(static_cast<std::size_t>(std::ceil(rangeMs / binMs)) + 1, 0) {}

void LatencyHistogram::record(double ms) {
    if (!std::isfinite(ms)) return;
    ms = std::max(ms, 0.0);
    const double index = std::floor(ms / binMs_);
    const std::size_t last = bins_.size() - 1;
    ++bins_[index >= static_cast<double>(last) ? last : static_cast<std::size_t>(index)];
    maxMs_ = count_ == 0 ? ms : std::max(maxMs_, ms);
    ++count_;
}

double LatencyHistogram::percentileMs(double q) const {
    if (count_ == 0) return 0.0;
    const auto rank = static_cast<std::uint64_t>(
        std::max(1.0, std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_))));
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < bins_.size(); ++i) {
        seen += bins_[i];
        if (seen >= rank)
            return i + 1 == bins_.size() ? maxMs_
                                         : std::min(maxMs_, static_cast<double>(i + 1) * binMs_);
    }
    return maxMs_;
}

std::uint64_t LatencyHistogram::countAbove(double ms) const {
    const auto first = static_cast<std::size_t>(std::max(0.0, std::floor(ms / binMs_)) + 1);
    std::uint64_t n = 0;
    for (std::size_t i = std::min(first, bins_.size()); i < bins_.size(); ++i) n += bins_[i];
    return n;
}

void LatencyHistogram::reset() {
    std::fill(bins_.begin(), bins_.end(), 0);
    count_ = 0;
    maxMs_ = 0.0;
}

}  // namespace vgr
