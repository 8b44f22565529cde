#include "tests/bench/BenchStats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vgr::bench {

std::optional<TimingSummary> TimingSamples::summary() const {
    if (ms_.empty()) return std::nullopt;
    std::vector<double> sorted = ms_;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    TimingSummary s;
    s.samples = static_cast<int>(n);
    s.medianMs = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    s.meanMs = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(n);
    const auto nearestRank = [&](double q) {
        const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
        return sorted[std::clamp<std::size_t>(rank, 1, n) - 1];
    };
    s.p10Ms = nearestRank(0.10);
    s.p99Ms = nearestRank(0.99);
    s.maxMs = sorted.back();
    return s;
}

nlohmann::json toJson(const std::optional<TimingSummary>& s) {
    if (!s) return nullptr;
    return {{"n", s->samples},      {"p10_ms", s->p10Ms}, {"median_ms", s->medianMs},
            {"mean_ms", s->meanMs}, {"p99_ms", s->p99Ms}, {"max_ms", s->maxMs}};
}

}  // namespace vgr::bench
