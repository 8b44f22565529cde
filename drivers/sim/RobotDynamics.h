#pragma once
// The simulated arm's motion: commands take effect `latency` after they arrive; the tool then
// follows the commanded pose (plus its velocity feed-forward) with a second-order tracker that
// respects speed and acceleration limits on translation and on rotation and decelerates in time
// so that it does not overshoot on its own. Targets outside the workspace box are clamped into
// it and reported. Plain value type, not thread safe: the cell guards it with a mutex.

#include "core/common/Status.h"
#include "core/geometry/Pose.h"
#include "core/robot/RobotTypes.h"
#include "drivers/sim/Scene.h"

#include <deque>
#include <optional>
#include <string>

namespace vgr::sim {

class RobotDynamics {
  public:
    explicit RobotDynamics(const RobotModel& model);

    struct Admission {
        Status status = Status::success();  // failure: rejected, nothing queued
        bool clamped = false;               // queued, but limited (see `clampReason`)
        std::string clampReason;
    };
    // Queues `command`, received at `receivedS`; it takes effect at receivedS + latency.
    Admission submit(const RobotCommand& command, double receivedS);

    // Advances the dynamics by `dt` from `startS`.
    void step(double startS, double dt);

    // Decelerates to rest at the acceleration limits and drops every pending command.
    void brake();

    const Pose& pose() const { return pose_; }
    Vector6d velocity() const;  // mm/s and rad/s, base frame
    bool atRest() const;
    const RobotModel& model() const { return model_; }
    std::size_t pendingCommands() const { return pending_.size(); }

    // The tracker's approach speed for a remaining distance: linear near the target, then the
    // speed from which the acceleration limit can still stop in that distance, capped.
    static double approachSpeed(double distance, double maxSpeed, double maxAccel);

  private:
    struct Queued {
        double effectiveS;
        RobotCommand command;
    };
    void brakeStep(double dt);

    RobotModel model_;
    Pose pose_;
    Eigen::Vector3d linearVelocity_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d angularVelocity_ = Eigen::Vector3d::Zero();
    std::deque<Queued> pending_;
    std::optional<Queued> active_;
    bool braking_ = false;
    int stepsSinceOrthonormalize_ = 0;
};

}  // namespace vgr::sim
