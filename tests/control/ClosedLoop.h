#pragma once
// One control tick against the TestPlant, as the runtime will do it: newest observation and
// robot state in, PoseServo, SafetyLimiter, command out, then the plant runs one period.

#include "core/control/PoseServo.h"
#include "core/control/SafetyLimiter.h"
#include "core/control/StepTest.h"

#include "TestPlant.h"

namespace vgr::test {

class ClosedLoop {
  public:
    ClosedLoop(TestPlant& plant, PoseServo& servo, SafetyLimiter& limiter,
               double controlRateHz = 100.0);

    ServoInput input() const;
    void tick();
    void run(double durationS);

    double periodS() const { return period_; }
    // Whether the servo is told the target's acceleration (as the tracker's filter estimates it).
    void setReportAcceleration(bool on) { reportAcceleration_ = on; }
    const RobotCommand& lastCommand() const { return limiter_.lastSent(); }
    // The target as the camera last saw it, in the camera frame.
    Vector6d observedAxes() const;

  private:
    TestPlant& plant_;
    PoseServo& servo_;
    SafetyLimiter& limiter_;
    double period_;
    bool reportAcceleration_ = true;
};

// A step on one axis' set point of the servo, the others held, on the TestPlant with the target
// centred below the camera at `standoffMm`; the response is what the camera reports.
StepMetrics runStepOnPlant(const GainProfile& gains, const ServoOptions& options, Axis axis,
                           double amplitude, double durationS, double standoffMm = 300.0,
                           std::vector<ResponseSample>* samples = nullptr);

}  // namespace vgr::test
