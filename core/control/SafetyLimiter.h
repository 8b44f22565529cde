#pragma once
// The one place every robot command passes before it is sent. Relative to the last command it
// sent, it keeps the tool position inside the workspace box (braking before a wall, not at it),
// and limits linear/angular speed, acceleration and the correction per tick. A command with a
// non-finite value, or any command while an operator stop is engaged, becomes a controlled stop:
// the last safe command decelerated at the maximum acceleration. Every limiting is counted with
// its reason. Pure and allocation-free; the control thread owns it.

#include "core/control/SafetyLimits.h"
#include "core/robot/RobotTypes.h"

#include <array>
#include <cstdint>

namespace vgr {

enum class LimitReason : int {
    NonFinite = 0,
    NotInitialised,
    Workspace,
    LinearSpeed,
    AngularSpeed,
    LinearAcceleration,
    AngularAcceleration,
    LinearStep,
    AngularStep,
    Stop,
};
inline constexpr int kLimitReasonCount = 10;
const char* toString(LimitReason reason);

class SafetyLimiter {
  public:
    explicit SafetyLimiter(const SafetyLimits& limits = {});

    // Invalid limits are refused and the old ones kept.
    Status setLimits(const SafetyLimits& limits);
    const SafetyLimits& limits() const { return limits_; }

    // Starts from where the robot is (call when control starts or resumes).
    void reset(const Pose& toolInBase, const Vector6d& velocityInBase = Vector6d::Zero());
    bool initialised() const { return initialised_; }

    // The command to send instead of `desired`. dt = time since the last command.
    RobotCommand limit(const RobotCommand& desired, double dt);
    // A controlled stop from the last command (used for hold and stop verdicts).
    RobotCommand brake(double timestampS, double dt);

    // Operator stop: from the next command on, every command is a controlled stop until cleared.
    void engageStop() { stopEngaged_ = true; }
    void clearStop() { stopEngaged_ = false; }
    bool stopEngaged() const { return stopEngaged_; }

    const RobotCommand& lastSent() const { return last_; }
    std::uint64_t clampedCommands() const { return clampedCommands_; }
    std::uint64_t count(LimitReason r) const { return counts_[static_cast<int>(r)]; }
    // Bit (1 << reason) for each reason that limited the last command.
    unsigned lastReasons() const { return lastReasons_; }

  private:
    double sanitiseDt(double dt) const;
    RobotCommand brakeFromLast(double timestampS, double dt);
    void note(LimitReason r) { lastReasons_ |= 1u << static_cast<int>(r); }
    Eigen::Vector3d limitLinear(const Eigen::Vector3d& desired, double dt);
    Eigen::Vector3d limitAngular(const Eigen::Matrix3d& desired, double dt);
    RobotCommand finish(double timestampS, const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                        double dt);
    bool insideBox(const Eigen::Vector3d& p) const;

    SafetyLimits limits_;
    RobotCommand last_;
    Eigen::Vector3d lastLinearVelocity_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d lastAngularVelocity_ = Eigen::Vector3d::Zero();
    bool initialised_ = false;
    bool stopEngaged_ = false;
    std::uint64_t clampedCommands_ = 0;
    std::array<std::uint64_t, kLimitReasonCount> counts_{};
    unsigned lastReasons_ = 0;
};

}  // namespace vgr
