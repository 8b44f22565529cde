#include "ClosedLoop.h"

#include <numbers>

namespace vgr::test {

ClosedLoop::ClosedLoop(TestPlant& plant, PoseServo& servo, SafetyLimiter& limiter,
                       double controlRateHz)
    : plant_(plant), servo_(servo), limiter_(limiter), period_(1.0 / controlRateHz) {
    limiter_.reset(plant_.toolPose(), plant_.toolVelocity());
}

ServoInput ClosedLoop::input() const {
    ServoInput in;
    in.timestampS = plant_.nowS();
    in.robotLatencyS = 0.030;
    in.commandedToolInBase = limiter_.lastSent().targetToolInBase;
    in.measuredToolInBase = plant_.toolPose();
    in.toolVelocityInBase = plant_.toolVelocity();
    if (const auto& o = plant_.latestObservation()) {
        in.hasObservation = true;
        in.targetInCamera = o->targetInCamera;
        in.targetVelocityInCamera = o->velocityInCamera;
        in.velocityValid = o->velocityValid;
        if (reportAcceleration_) in.targetAccelerationInCamera = o->accelerationInCamera;
        in.observationAgeS = plant_.nowS() - o->captureS;
        in.toolAtImageKnown = true;
        in.toolInBaseAtImage = o->toolAtCapture;
        in.toolVelocityAtImage = o->toolVelocityAtCapture;
    }
    return in;
}

void ClosedLoop::tick() {
    const RobotCommand wanted = servo_.update(input(), period_);
    plant_.sendCommand(limiter_.limit(wanted, period_));
    plant_.advance(period_);
}

void ClosedLoop::run(double durationS) {
    const int ticks = static_cast<int>(durationS / period_ + 0.5);
    for (int i = 0; i < ticks; ++i) tick();
}

Vector6d ClosedLoop::observedAxes() const {
    Vector6d v = Vector6d::Zero();
    if (const auto& o = plant_.latestObservation()) {
        v.head<3>() = o->targetInCamera.translation();
        v.tail<3>() = rotationVector(o->targetInCamera.linear());
    }
    return v;
}

StepMetrics runStepOnPlant(const GainProfile& gains, const ServoOptions& options, Axis axis,
                           double amplitude, double durationS, double standoffMm,
                           std::vector<ResponseSample>* samples) {
    const Pose target = poseFromXyzRpy(0.0, 0.0, 0.0, std::numbers::pi, 0.0, 0.0);
    TestPlant plant(PlantConfig{}, poseFromXyzRpy(0.0, 0.0, standoffMm, std::numbers::pi, 0.0, 0.0),
                    [target](double) { return target; });
    PoseServo servo(gains, options);
    Vector6d held = Vector6d::Zero();
    held[2] = standoffMm;
    servo.setSetpoints(held);
    SafetyLimiter limiter;
    ClosedLoop loop(plant, servo, limiter);
    loop.run(0.2);  // the first frames arrive
    StepTest step(axis, amplitude, durationS);
    step.start(held, plant.nowS());
    servo.setSetpoints(step.setpoints());
    while (!step.finished(plant.nowS())) {
        loop.tick();
        step.record(plant.nowS(), loop.observedAxes()[static_cast<int>(axis)]);
    }
    if (samples) *samples = step.samples();
    return step.metrics();
}

}  // namespace vgr::test
