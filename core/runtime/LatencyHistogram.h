#pragma once
// A histogram of durations with fixed bins, allocated once: record() is safe inside the control
// tick (no allocation, no lock), so the loop can be measured for hours. Percentiles are read
// from the bins, to within one bin width (10 µs by default); the maximum is exact.

#include <cstdint>
#include <vector>

namespace vgr {

class LatencyHistogram {
  public:
    // Bins of `binMs` up to `rangeMs`; longer values land in an overflow bin (the maximum stays
    // exact).
    explicit LatencyHistogram(double binMs = 0.01, double rangeMs = 500.0);

    void record(double ms);
    std::uint64_t count() const { return count_; }
    double maxMs() const { return count_ ? maxMs_ : 0.0; }
    // The upper edge of the bin that holds the q-th value (q in [0, 1]); 0 when empty.
    double percentileMs(double q) const;
    // Values above `ms`.
    std::uint64_t countAbove(double ms) const;
    void reset();

  private:
    double binMs_;
    std::vector<std::uint64_t> bins_;  // the last one is the overflow
    std::uint64_t count_ = 0;
    double maxMs_ = 0.0;
};

}  // namespace vgr
