#pragma once
// The law that turns a target observation into a tool command: six AxisControllers on the
// target's pose relative to the tool, plus feed-forward of the target's own velocity and
// compensation of the camera-to-robot latency.
//
// Axis values ("measured") are the target's pose in the tool (= left camera) frame: x, y of the
// centroid, z its distance, and the rotation vector of its orientation, whose roll/pitch parts
// are zero when the camera looks along the surface normal and whose yaw is zero when the image x
// axis lies along the target's major axis. Set points are the desired values (standoff in z).
// The sign of the normal and the 180 degree ambiguity of the major axis are resolved toward the
// rotation closest to the set point. The loops' output is a tool twist in the tool frame; the
// command is that twist (plus feed-forward) integrated from the current COMMANDED pose.
//
// Latency compensation (Smith-predictor style): the target's base-frame pose at the image time is
// predicted forward by observation age + robot latency with its estimated velocity and
// acceleration, and the loops see it relative to the commanded pose, which is where the robot
// will be when the command acts. The feed-forward is the target's velocity at that same moment:
// on a curve, the velocity at the image time points along an old tangent, and at 500 mm/s on the
// paper's loop that alone left the tool 40 mm behind.
// It is suspended while an axis is overridden (relay tuning must see the real loop delay).
//
// Start tracking with reset(); enable() is for switching without a jump in the tool velocity.
// Pure: no threads, no I/O, no allocation in update().

#include "core/control/AxisController.h"
#include "core/control/PidGains.h"
#include "core/robot/RobotTypes.h"

#include <array>
#include <optional>

namespace vgr {

struct ServoInput {
    double timestampS = 0.0;
    bool hasObservation = false;
    // Target frame: origin at the centroid, z along the surface normal (either sign), x along the
    // major axis (either sign). Camera frame: OpenCV convention, mm.
    Pose targetInCamera = Pose::Identity();
    // Apparent velocity as perception estimates it: rate of the target's camera-frame position
    // (mm/s) and angular velocity of its camera-frame orientation (rad/s), camera frame.
    Vector6d targetVelocityInCamera = Vector6d::Zero();
    // The target's own acceleration (mm/s^2, camera axes), so the prediction bends with a turn
    // and the feed-forward is the velocity the target will have when the command acts.
    Eigen::Vector3d targetAccelerationInCamera = Eigen::Vector3d::Zero();
    bool velocityValid = false;
    std::array<bool, kAxisCount> trusted{true, true, true, true, true, true};
    double observationAgeS = 0.0;  // image time to now
    double robotLatencyS = 0.0;    // command issued to robot moving
    // Where the camera was, and how it moved, when the image was taken. When unknown, the pose
    // is extrapolated back from the measured pose and the current velocity.
    bool toolAtImageKnown = false;
    Pose toolInBaseAtImage = Pose::Identity();
    Vector6d toolVelocityAtImage = Vector6d::Zero();  // base frame
    Pose commandedToolInBase = Pose::Identity();      // the last command sent
    Pose measuredToolInBase = Pose::Identity();       // robot state
    Vector6d toolVelocityInBase = Vector6d::Zero();   // robot state, base frame
};

struct ServoOptions {
    bool feedForward = true;
    bool latencyCompensation = true;
    bool rotateAboutTarget = true;  // orbit the centroid so rotating does not shift it sideways
    double maxPredictionS = 0.3;    // never predict further ahead than this
};

class PoseServo {
  public:
    explicit PoseServo(const GainProfile& gains = {}, const ServoOptions& options = {});

    void setGains(const GainProfile& gains);  // keeps loop state
    const GainProfile& gains() const { return gains_; }
    void setOptions(const ServoOptions& options) { options_ = options; }
    const ServoOptions& options() const { return options_; }

    // Desired target pose relative to the tool: x, y [mm], standoff z [mm], roll, pitch, yaw.
    void setSetpoints(const Vector6d& setpoints) { setpoints_ = setpoints; }
    const Vector6d& setpoints() const { return setpoints_; }

    void reset();
    void enable(const Vector6d& currentToolTwist);
    // AxisController::setSwitchOnToProportional on every axis.
    void setSwitchOnToProportional(bool on) {
        for (AxisController& loop : loops_) loop.setSwitchOnToProportional(on);
    }

    // Relay tuning drives one axis directly (tool-twist component, loop sign convention: a
    // positive value raises the loop's measurement, i.e. lowers `measured`).
    void setAxisOverride(Axis axis, double output);
    void clearAxisOverride(Axis axis);

    RobotCommand update(const ServoInput& input, double dt);
    // The last command was cut by the safety limiter: no loop integrates that tick.
    void rejectLastIntegration();

    // Telemetry of the last update.
    const Vector6d& measured() const { return measured_; }
    const Vector6d& loopOutput() const { return loopOutput_; }    // tool frame
    const Vector6d& feedForward() const { return feedForward_; }  // base frame
    bool compensated() const { return compensated_; }
    const AxisController& controller(Axis a) const { return loops_[static_cast<int>(a)]; }
    // The value the loop of `a` regulates, and its set point (loop sign convention).
    double loopMeasurement(Axis a) const { return -measured_[static_cast<int>(a)]; }
    double loopSetpoint(Axis a) const { return -setpoints_[static_cast<int>(a)]; }

  private:
    Pose cameraAtImage(const ServoInput& in) const;
    Vector6d targetVelocityInBase(const ServoInput& in, const Pose& cameraAtImage) const;
    Vector6d axisValues(const Pose& targetInTool) const;

    GainProfile gains_;
    ServoOptions options_;
    std::array<AxisController, kAxisCount> loops_;
    std::array<std::optional<double>, kAxisCount> overrides_{};
    Vector6d setpoints_ = Vector6d::Zero();
    Vector6d measured_ = Vector6d::Zero();
    Vector6d loopOutput_ = Vector6d::Zero();
    Vector6d feedForward_ = Vector6d::Zero();
    // The angular axes a feed-forward drove on the last update (a turning target's rate).
    std::array<bool, kAxisCount> angularFeedForwardOn_{};
    bool compensated_ = false;
};

}  // namespace vgr
