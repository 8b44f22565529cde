#include "core/control/PoseServo.h"

#include "core/geometry/SteadyTurn.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vgr {
namespace {

Eigen::Matrix3d expRotation(const Eigen::Vector3d& rv) {
    const double angle = rv.norm();
    if (angle < 1e-15) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, rv / angle).toRotationMatrix();
}

bool allFinite(const Pose& p) { return p.matrix().allFinite(); }

// Where a target at velocity v with acceleration a is after h seconds, and how fast it then
// moves. The acceleration's part across the velocity turns it (a coordinated turn at rate
// |a_n| / |v|): the target is followed along its arc. A plain p + v h + a h^2 / 2 speeds the
// target up on every turn, by sqrt(1 + (w h)^2), and places it outside the arc; at 500 mm/s on
// the paper loop's bends the arc cut the lateral error by a fifth (12.7 to 10.4 mm RMS).
struct Extrapolation {
    Eigen::Vector3d displacement;
    Eigen::Vector3d velocity;
};

Extrapolation extrapolate(const Eigen::Vector3d& v, const Eigen::Vector3d& a, double h) {
    const double speed = v.norm();
    const Extrapolation straight{v * h + 0.5 * a * h * h, v + a * h};
    if (speed < 1e-6) return straight;
    const Eigen::Vector3d along = v / speed;
    const double tangential = a.dot(along);
    const Eigen::Vector3d normalPart = a - tangential * along;
    const double w = normalPart.norm() / speed;  // turn rate, rad/s
    if (w * h < 1e-9) return straight;
    const Eigen::Vector3d axis = along.cross(normalPart.normalized());
    const TurnMotion arc = turnAtSteadyRate(v, axis, w, h);
    // The speed changes along the arc: half the turn is the mean direction of that change.
    const Eigen::Vector3d halfway = turnAtSteadyRate(along, axis, w, 0.5 * h).velocity;
    return {arc.displacement + 0.5 * tangential * h * h * halfway,
            arc.velocity * ((speed + tangential * h) / speed)};
}

}  // namespace

PoseServo::PoseServo(const GainProfile& gains, const ServoOptions& options) : options_(options) {
    setGains(gains);
}

void PoseServo::setGains(const GainProfile& gains) {
    gains_ = gains;
    for (Axis a : kAllAxes) {
        AxisController& loop = loops_[static_cast<int>(a)];
        loop.setGains(gains[a]);
        loop.setComputeRate(gains.sampledAtRate ? gains.rateHz : 0.0);
    }
}

void PoseServo::reset() {
    for (AxisController& loop : loops_) loop.reset();
    overrides_.fill(std::nullopt);
    loopOutput_.setZero();
    feedForward_.setZero();
    angularFeedForwardOn_.fill(false);
}

void PoseServo::enable(const Vector6d& currentToolTwist) {
    for (int i = 0; i < kAxisCount; ++i) loops_[i].enable(currentToolTwist[i]);
}

void PoseServo::setAxisOverride(Axis axis, double output) {
    overrides_[static_cast<int>(axis)] = std::isfinite(output) ? output : 0.0;
}

void PoseServo::clearAxisOverride(Axis axis) {
    const int i = static_cast<int>(axis);
    if (overrides_[i]) loops_[i].enable(*overrides_[i]);
    overrides_[i].reset();
}

Pose PoseServo::cameraAtImage(const ServoInput& in) const {
    if (in.toolAtImageKnown && allFinite(in.toolInBaseAtImage)) return in.toolInBaseAtImage;
    const double age = std::clamp(in.observationAgeS, 0.0, options_.maxPredictionS);
    Pose p = in.measuredToolInBase;
    if (!in.toolVelocityInBase.allFinite()) return p;
    p.translation() -= in.toolVelocityInBase.head<3>() * age;
    p.linear() = expRotation(-in.toolVelocityInBase.tail<3>() * age) * p.linear();
    return p;
}

Vector6d PoseServo::targetVelocityInBase(const ServoInput& in, const Pose& camera) const {
    const Vector6d& cam = in.toolAtImageKnown ? in.toolVelocityAtImage : in.toolVelocityInBase;
    const Eigen::Matrix3d& r = camera.linear();
    const Eigen::Vector3d offset = r * in.targetInCamera.translation();  // camera to target, base
    Vector6d v;
    // Rigid-body kinematics: the target moves with the camera plus its apparent motion.
    v.head<3>() =
        cam.head<3>() + cam.tail<3>().cross(offset) + r * in.targetVelocityInCamera.head<3>();
    v.tail<3>() = cam.tail<3>() + r * in.targetVelocityInCamera.tail<3>();
    return v.allFinite() ? v : Vector6d::Zero();
}

Vector6d PoseServo::axisValues(const Pose& targetInTool) const {
    Eigen::Matrix3d r = targetInTool.linear();
    // A normal pointing at the camera is the same surface: flip it (rotate pi about the target x).
    if (r(2, 2) < 0.0)
        r = r * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Vector3d wanted = setpoints_.tail<3>();
    const Eigen::Vector3d a = rotationVector(r);
    const Eigen::Vector3d b = rotationVector(
        r * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix());
    Vector6d v;
    v.head<3>() = targetInTool.translation();
    v.tail<3>() = (a - wanted).norm() <= (b - wanted).norm() ? a : b;
    return v;
}

void PoseServo::rejectLastIntegration() {
    for (int i = 0; i < kAxisCount; ++i)
        if (!overrides_[i]) loops_[i].rejectLastIntegration();
}

RobotCommand PoseServo::update(const ServoInput& in, double dt) {
    RobotCommand cmd;
    cmd.timestampS = in.timestampS;
    const Pose commanded =
        allFinite(in.commandedToolInBase) ? in.commandedToolInBase : in.measuredToolInBase;
    cmd.targetToolInBase = commanded;
    loopOutput_.setZero();
    feedForward_.setZero();
    compensated_ = false;

    const bool observed = in.hasObservation && allFinite(in.targetInCamera) && allFinite(commanded);
    if (!observed || !std::isfinite(dt) || dt <= 0.0) {
        for (int i = 0; i < kAxisCount; ++i)
            if (!overrides_[i]) loops_[i].hold();
        return cmd;  // hold the commanded pose; the limiter brakes it
    }

    const Pose camera = cameraAtImage(in);
    const bool haveVelocity = in.velocityValid && in.targetVelocityInCamera.allFinite();
    Vector6d targetVelocity = haveVelocity ? targetVelocityInBase(in, camera) : Vector6d::Zero();
    const Eigen::Vector3d acceleration = camera.linear() * in.targetAccelerationInCamera;
    const bool haveAcceleration = haveVelocity && acceleration.allFinite();
    bool anyOverride = false;
    for (const auto& o : overrides_) anyOverride = anyOverride || o.has_value();
    const bool predicting = options_.latencyCompensation && !anyOverride;
    // The loops compare the target with the last command sent, which left one tick ago and acts
    // at (now - dt) + latency: that is the time to predict the target to. This command adds one
    // tick of motion to it and so holds the target's pose of now + latency. Predicting to
    // now + latency against the last command put the tool a tick ahead of the target (1.2 mm at
    // 100 mm/s).
    const double horizon =
        std::clamp(in.observationAgeS + in.robotLatencyS - dt, 0.0, options_.maxPredictionS);
    // Where the target will be, and how fast it will move, when this command acts.
    const Extrapolation ahead =
        extrapolate(targetVelocity.head<3>(),
                    haveAcceleration ? acceleration : Eigen::Vector3d::Zero(), horizon);

    Pose targetInTool = in.targetInCamera;
    if (predicting && allFinite(camera)) {
        Pose targetInBase = camera * in.targetInCamera;
        targetInBase.translation() += ahead.displacement;
        targetInBase.linear() =
            expRotation(targetVelocity.tail<3>() * horizon) * targetInBase.linear();
        targetInTool = commanded.inverse(Eigen::Isometry) * targetInBase;
        compensated_ = true;
    }
    measured_ = axisValues(targetInTool);

    // Loops regulate the negated values: moving the tool by +u moves the target by -u in the
    // tool frame, and the controller expects a plant of positive gain.
    for (int i = 0; i < kAxisCount; ++i) {
        if (overrides_[i]) {
            loops_[i].hold();
            loopOutput_[i] = *overrides_[i];
        } else if (!in.trusted[i] || !std::isfinite(measured_[i])) {
            loopOutput_[i] = loops_[i].hold();
        } else {
            loopOutput_[i] = loops_[i].update(-setpoints_[i], -measured_[i], dt);
        }
    }

    Eigen::Vector3d linear = loopOutput_.head<3>();
    const Eigen::Vector3d angular = loopOutput_.tail<3>();
    if (options_.rotateAboutTarget) linear += targetInTool.translation().cross(angular);

    const Eigen::Matrix3d& rc = commanded.linear();
    Vector6d twistInBase;
    twistInBase << rc * linear, rc * angular;

    if (options_.feedForward && haveVelocity) {
        // Move with the target as a rigid body attached to it, at the velocity it will have when
        // this command acts, then drop untrusted axes.
        const Eigen::Vector3d targetPosition = (camera * in.targetInCamera).translation();
        if (predicting) targetVelocity.head<3>() = ahead.velocity;
        Vector6d ffBase;
        ffBase.head<3>() = targetVelocity.head<3>() +
                           targetVelocity.tail<3>().cross(commanded.translation() - targetPosition);
        ffBase.tail<3>() = targetVelocity.tail<3>();
        Vector6d ffTool;
        ffTool << rc.transpose() * ffBase.head<3>(), rc.transpose() * ffBase.tail<3>();
        for (int i = 0; i < kAxisCount; ++i)
            if (!in.trusted[i] || overrides_[i]) ffTool[i] = 0.0;
        // A turning target's rate drives the angular axes from the moment it is known; until
        // then their integrators carried the turn, and they hand it over (a bumpless switch).
        for (int i = 3; i < kAxisCount; ++i) {
            const bool on = ffTool[i] != 0.0;
            if (on && !angularFeedForwardOn_[i]) loops_[i].handOverToFeedForward(ffTool[i]);
            angularFeedForwardOn_[i] = on;
        }
        feedForward_ << rc * ffTool.head<3>(), rc * ffTool.tail<3>();
        twistInBase += feedForward_;
    } else {
        angularFeedForwardOn_.fill(false);
    }

    cmd.targetToolInBase.translation() = commanded.translation() + twistInBase.head<3>() * dt;
    cmd.targetToolInBase.linear() = expRotation(twistInBase.tail<3>() * dt) * rc;
    cmd.velocityFeedForward = twistInBase;
    return cmd;
}

}  // namespace vgr
