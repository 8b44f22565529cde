#include "core/control/StepTest.h"

#include <algorithm>
#include <cmath>

namespace vgr {

StepTest::StepTest(Axis axis, double amplitude, double durationS, double sampleRateHz)
    : axis_(axis),
      amplitude_(std::isfinite(amplitude) ? amplitude : 0.0),
      durationS_(std::isfinite(durationS) ? std::clamp(durationS, 0.0, 600.0) : 0.0) {
    const double rate = (std::isfinite(sampleRateHz) && sampleRateHz > 0.0)
                            ? std::min(sampleRateHz, 10000.0)
                            : 100.0;
    // Room for jittery ticks: 1.5 times the nominal count.
    samples_.reserve(static_cast<std::size_t>(durationS_ * rate * 1.5) + 16);
}

void StepTest::start(const Vector6d& heldSetpoints, double nowS) {
    held_ = heldSetpoints;
    startS_ = nowS;
    started_ = true;
    samples_.clear();
}

Vector6d StepTest::setpoints() const {
    Vector6d s = held_;
    if (started_) s[static_cast<int>(axis_)] += amplitude_;
    return s;
}

void StepTest::record(double nowS, double measured) {
    if (!started_ || samples_.size() == samples_.capacity() || !std::isfinite(nowS)) return;
    const double sp = held_[static_cast<int>(axis_)] + amplitude_;
    samples_.push_back({nowS - startS_, sp, measured});
}

double StepTest::progress(double nowS) const {
    if (!started_ || durationS_ <= 0.0) return started_ ? 1.0 : 0.0;
    return std::clamp((nowS - startS_) / durationS_, 0.0, 1.0);
}

StepMetrics StepTest::metrics() const {
    const double initial = held_[static_cast<int>(axis_)];
    return computeStepMetrics(samples_, initial, initial + amplitude_);
}

}  // namespace vgr
