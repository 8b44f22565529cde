#include "SessionInvariants.h"

#include "ui/ModeBar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vgr::test {

namespace {

// Rounding room: the limiter's own arithmetic, and the re-orthonormalised rotation.
constexpr double kTolerance = 1e-6;

bool finite(const Pose& p) { return p.matrix().allFinite(); }

std::string format(const char* fmt, double a, double b) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, fmt, a, b);
    return buffer;
}

bool followsCamera(OperatorMode m) {
    return m == OperatorMode::Tracking || m == OperatorMode::TargetLost ||
           m == OperatorMode::ContourApproach || m == OperatorMode::ContourRunning;
}

}  // namespace

SessionInvariants::SessionInvariants(const SafetyLimits& limits, double controlPeriodS)
    : limits_(limits), periodS_(controlPeriodS) {}

void SessionInvariants::operatorStopped(double nowS) {
    stopped_ = true;
    stoppedAtS_ = nowS;
}

void SessionInvariants::operatorStarted() { stopped_ = false; }

void SessionInvariants::commandSent(const RobotCommand& command) {
    tickCommands_.push_back(command);
}

void SessionInvariants::violation(double nowS, const std::string& what) {
    if (violations_.size() < 50) violations_.push_back(format("t = %.3f s: ", nowS, 0.0) + what);
}

void SessionInvariants::checkCommand(double nowS, const RobotCommand& c, const RobotState& robot,
                                     bool mustNotSpeedUp, const char* why) {
    ++commandsChecked_;
    if (!finite(c.targetToolInBase) || !c.velocityFeedForward.allFinite() ||
        !std::isfinite(c.timestampS)) {
        violation(nowS, "a command holds a NaN or an infinity");
        return;
    }
    const Eigen::Vector3d p = c.targetToolInBase.translation();
    if (((p.array() < limits_.workspaceMin.array() - kTolerance) ||
         (p.array() > limits_.workspaceMax.array() + kTolerance))
            .any())
        violation(nowS, "a command leaves the workspace box");
    const Eigen::Vector3d v = c.velocityFeedForward.head<3>();
    const Eigen::Vector3d w = c.velocityFeedForward.tail<3>();
    if (v.norm() > limits_.maxLinearSpeed * (1.0 + kTolerance) + kTolerance)
        violation(nowS, format("linear speed %.1f mm/s above the limit %.1f", v.norm(),
                               limits_.maxLinearSpeed));
    if (w.norm() > limits_.maxAngularSpeed * (1.0 + kTolerance) + kTolerance)
        violation(nowS, format("angular speed %.3f rad/s above the limit %.3f", w.norm(),
                               limits_.maxAngularSpeed));
    if (havePrevious_) {
        const double dt = std::clamp(c.timestampS - previous_.timestampS, 1e-4, 0.1);
        // From the previous command, or, when a mode (re)started and the limiter took the
        // robot's own pose and velocity as its start, from the robot (its velocity clamped to
        // the speed limits, as the limiter takes it).
        const Eigen::Vector3d fromLast = previous_.velocityFeedForward.head<3>();
        const Eigen::Vector3d fromLastW = previous_.velocityFeedForward.tail<3>();
        auto clamped = [](Eigen::Vector3d x, double limit) {
            return x.norm() > limit ? Eigen::Vector3d(x * (limit / x.norm())) : x;
        };
        const Eigen::Vector3d robotV = robot.toolVelocity.head<3>();
        const Eigen::Vector3d robotW = robot.toolVelocity.tail<3>();
        const double dv = std::min({(v - fromLast).norm(), (v - robotV).norm(),
                                    (v - clamped(robotV, limits_.maxLinearSpeed)).norm()});
        const double dw = std::min({(w - fromLastW).norm(), (w - robotW).norm(),
                                    (w - clamped(robotW, limits_.maxAngularSpeed)).norm()});
        const double step = std::min((p - previous_.targetToolInBase.translation()).norm(),
                                     (p - robot.toolInBase.translation()).norm());
        if (dv > limits_.maxLinearAcceleration * dt * (1.0 + kTolerance) + kTolerance)
            violation(nowS, format("linear acceleration %.0f mm/s^2 above the limit %.0f", dv / dt,
                                   limits_.maxLinearAcceleration));
        if (dw > limits_.maxAngularAcceleration * dt * (1.0 + kTolerance) + kTolerance)
            violation(nowS, format("angular acceleration %.2f rad/s^2 above the limit %.2f",
                                   dw / dt, limits_.maxAngularAcceleration) +
                                format(" (|w| %.4f -> %.4f rad/s", fromLastW.norm(), w.norm()) +
                                format(" over %.4f s; robot %.4f rad/s)", dt,
                                       robot.toolVelocity.tail<3>().norm()));
        if (step > limits_.maxLinearStepPerTick + kTolerance)
            violation(nowS, format("a step of %.2f mm in one tick, above the limit %.2f", step,
                                   limits_.maxLinearStepPerTick));
        if (mustNotSpeedUp &&
            (v.norm() > fromLast.norm() + kTolerance || w.norm() > fromLastW.norm() + kTolerance))
            violation(nowS, format("the command speeds up (%.2f -> %.2f mm/s) ", fromLast.norm(),
                                   v.norm()) +
                                why);
    }
    previous_ = c;
    havePrevious_ = true;
}

void SessionInvariants::tickEnded(double nowS, const SessionSnapshot& s, double robotStateAgeS,
                                  double frameAgeS) {
    if (ui::modeLabel(s.mode) == ui::ModeBar::tr("Unknown"))
        violation(nowS, "the snapshot reports a mode the mode bar does not know (" +
                            std::to_string(static_cast<int>(s.mode)) + ")");
    // Stale by the watchdog's own rule: the hold age, plus one period for the tick that reads
    // the data just before it turns stale.
    const bool robotStale = robotStateAgeS > limits_.robotStateHoldAgeS + periodS_;
    const bool cameraStale =
        followsCamera(previousMode_) && frameAgeS > limits_.observationHoldAgeS + periodS_;
    const char* why = stopped_      ? "after STOP"
                      : robotStale  ? "on a stale robot state"
                      : cameraStale ? "on stale camera frames"
                                    : "";
    for (const RobotCommand& c : tickCommands_)
        checkCommand(nowS, c, s.robot, stopped_ || robotStale || cameraStale, why);
    tickCommands_.clear();
    // STOP: standing still once the hardest braking from the top speed is over.
    const double brakingS = limits_.maxLinearSpeed / limits_.maxLinearAcceleration + 0.2;
    if (stopped_ && nowS - stoppedAtS_ > brakingS && !robotStale) {
        const double speed = s.robot.toolVelocity.head<3>().norm();
        if (speed > 1.0)
            violation(nowS, format("the robot moves at %.1f mm/s %.1f s after STOP", speed,
                                   nowS - stoppedAtS_));
    }
    if (!finite(s.robot.toolInBase) || !s.robot.toolVelocity.allFinite())
        violation(nowS, "the snapshot's robot state holds a NaN");
    const LoopStats& st = s.stats;
    for (double x : {st.cameraFps, st.perceptionMs, st.controlRateHz, st.controlJitterMs,
                     st.cameraToCommandLatencyMs, s.holds.fraction, s.holds.lastAgeMs})
        if (!std::isfinite(x)) violation(nowS, "the snapshot's loop figures hold a NaN");
    if (s.stepRun)
        for (const auto& sample : s.stepRun->samples)
            if (!std::isfinite(sample.timeS) || !std::isfinite(sample.setpoint) ||
                !std::isfinite(sample.measured))
                violation(nowS, "a step test's response holds a NaN");
    previousMode_ = s.mode;
}

}  // namespace vgr::test
