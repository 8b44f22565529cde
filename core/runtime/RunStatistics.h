#pragma once
// Summaries of a recorded signal: RMS, 95th percentile and maximum of its magnitude, and median
// and 99th percentile, as the run reports give them; and the rate of a periodic loop.

#include <cstddef>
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

// The rate of a loop over its last `windowS` seconds: ticks counted in the window divided by the
// time they span. A loop paced by absolute deadlines runs a few ticks back to back after a
// stall (catching up); they are counted, not inverted one by one, so the rate stays the true
// number of ticks per second (a smoothed 1/dt jumps to thousands of Hz on them). Right from
// the second tick; the buffer is allocated once, so tick() is safe inside a control loop.
class LoopRateMeter {
  public:
    explicit LoopRateMeter(double windowS = 1.0, std::size_t maxTicksInWindow = 2048);
    void tick(double timeS);  // a time going backwards restarts the measurement
    double rateHz() const;    // 0 until two ticks are in the window
    // Standard deviation of the periods between the ticks in the window, in milliseconds.
    double periodStdDevMs() const;
    std::size_t ticksInWindow() const { return count_; }
    void reset();

  private:
    double at(std::size_t i) const;  // i-th oldest tick in the window
    double windowS_;
    std::vector<double> times_;  // ring buffer
    std::size_t head_ = 0;       // next slot to write
    std::size_t count_ = 0;
};

}  // namespace vgr
