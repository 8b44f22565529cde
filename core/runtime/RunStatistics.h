#pragma once
// Summaries of a recorded signal: RMS, 95th percentile and maximum of its magnitude, and median
// and 99th percentile, as the run reports give them.

#include <vector>

namespace vgr {

struct ErrorSummary {
    double rms = 0.0;
    double p95 = 0.0;
    double max = 0.0;
    std::size_t count = 0;
};

ErrorSummary summarizeMagnitudes(const std::vector<double>& values);
// Percentile by nearest rank on a copy; 0 for an empty input. q in [0, 1].
double percentile(std::vector<double> values, double q);

}  // namespace vgr
