#include "core/runtime/RunStatistics.h"

#include <algorithm>
#include <cmath>

namespace vgr {

double percentile(std::vector<double> values, double q) {
    if (values.empty()) return 0.0;
    q = std::clamp(q, 0.0, 1.0);
    const auto rank =
        static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())) - 1.0 + 1e-9);
    const std::size_t k = std::min(rank, values.size() - 1);
    std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
    return values[k];
}

ErrorSummary summarizeMagnitudes(const std::vector<double>& values) {
    ErrorSummary s;
    std::vector<double> mags;
    mags.reserve(values.size());
    double sumSq = 0.0;
    for (double v : values) {
        if (!std::isfinite(v)) continue;
        mags.push_back(std::abs(v));
        sumSq += v * v;
    }
    s.count = mags.size();
    if (mags.empty()) return s;
    s.rms = std::sqrt(sumSq / static_cast<double>(mags.size()));
    s.max = *std::max_element(mags.begin(), mags.end());
    s.p95 = percentile(std::move(mags), 0.95);
    return s;
}

LoopRateMeter::LoopRateMeter(double windowS, std::size_t maxTicksInWindow)
    : windowS_(std::isfinite(windowS) && windowS > 0.0 ? windowS : 1.0),
      times_(std::max<std::size_t>(maxTicksInWindow, 2), 0.0) {}

void LoopRateMeter::reset() {
    head_ = 0;
    count_ = 0;
}

double LoopRateMeter::at(std::size_t i) const {
    return times_[(head_ + times_.size() - count_ + i) % times_.size()];
}

void LoopRateMeter::tick(double timeS) {
    if (!std::isfinite(timeS)) return;
    if (count_ > 0 && timeS < at(count_ - 1)) reset();
    times_[head_] = timeS;
    head_ = (head_ + 1) % times_.size();
    if (count_ < times_.size()) ++count_;
    // Forget the ticks that left the window (the newest always stays).
    while (count_ > 1 && at(0) <= timeS - windowS_) --count_;
}

double LoopRateMeter::rateHz() const {
    if (count_ < 2) return 0.0;
    const double span = at(count_ - 1) - at(0);
    return span > 0.0 ? static_cast<double>(count_ - 1) / span : 0.0;
}

double LoopRateMeter::periodStdDevMs() const {
    if (count_ < 3) return 0.0;
    const double n = static_cast<double>(count_ - 1);
    const double mean = (at(count_ - 1) - at(0)) / n;
    double sumSq = 0.0;
    for (std::size_t i = 1; i < count_; ++i) {
        const double d = at(i) - at(i - 1) - mean;
        sumSq += d * d;
    }
    return 1000.0 * std::sqrt(sumSq / n);
}

}  // namespace vgr
