#include "core/runtime/RunStatistics.h"

#include <algorithm>
#include <cmath>

namespace vgr {

double percentile(std::vector<double> values, double q) {
    if (values.empty()) return 0.0;
    q = std::clamp(q, 0.0, 1.0);
    const auto rank = static_cast<std::size_t>(
        std::ceil(q * static_cast<double>(values.size())) - 1.0 + 1e-9);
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

}  // namespace vgr
