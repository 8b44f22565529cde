#pragma once
// A step on one axis' set point with the others held: gives the set points to use at each tick,
// records the response, and computes the metrics at the end. Storage is reserved up front, so
// record() never allocates in the control tick.

#include "core/control/Axis.h"
#include "core/control/StepMetrics.h"
#include "core/geometry/Pose.h"

#include <vector>

namespace vgr {

class StepTest {
  public:
    // sampleRateHz: how often record() will be called (sizes the storage).
    StepTest(Axis axis, double amplitude, double durationS, double sampleRateHz = 100.0);

    void start(const Vector6d& heldSetpoints, double nowS);
    Vector6d setpoints() const;  // the held set points with the step applied
    void record(double nowS, double measured);

    Axis axis() const { return axis_; }
    double amplitude() const { return amplitude_; }
    double durationS() const { return durationS_; }
    bool started() const { return started_; }
    bool finished(double nowS) const { return started_ && nowS - startS_ >= durationS_; }
    double progress(double nowS) const;
    const std::vector<ResponseSample>& samples() const { return samples_; }
    StepMetrics metrics() const;

  private:
    Axis axis_;
    double amplitude_;
    double durationS_;
    Vector6d held_ = Vector6d::Zero();
    double startS_ = 0.0;
    bool started_ = false;
    std::vector<ResponseSample> samples_;
};

}  // namespace vgr
