#include "core/control/SafetyLimiter.h"

#include <algorithm>
#include <cmath>

namespace vgr {
namespace {

constexpr double kMinDtS = 1e-4;
constexpr double kMaxDtS = 0.1;  // a longer gap is treated as one tick of this length

// Largest speed toward a wall `distance` away that still stops in time at deceleration `a`,
// counting this tick's travel: v dt + v^2 / (2 a) <= distance.
double brakingSpeed(double distance, double a, double dt) {
    if (distance <= 0.0) return 0.0;
    return -a * dt + std::sqrt(a * a * dt * dt + 2.0 * a * distance);
}

// Scales v down to norm `limit`; returns true when it had to.
bool clampNorm(Eigen::Vector3d& v, double limit) {
    const double n = v.norm();
    if (n <= limit) return false;
    v *= limit / n;
    return true;
}

Eigen::Vector3d towardZero(const Eigen::Vector3d& v, double step) {
    const double n = v.norm();
    if (n <= step) return Eigen::Vector3d::Zero();
    return v * ((n - step) / n);
}

}  // namespace

const char* toString(LimitReason reason) {
    switch (reason) {
        case LimitReason::NonFinite:
            return "non-finite value";
        case LimitReason::NotInitialised:
            return "limiter not initialised";
        case LimitReason::Workspace:
            return "workspace box";
        case LimitReason::LinearSpeed:
            return "linear speed";
        case LimitReason::AngularSpeed:
            return "angular speed";
        case LimitReason::LinearAcceleration:
            return "linear acceleration";
        case LimitReason::AngularAcceleration:
            return "angular acceleration";
        case LimitReason::LinearStep:
            return "linear correction per tick";
        case LimitReason::AngularStep:
            return "angular correction per tick";
        case LimitReason::Stop:
            return "stop";
    }
    return "unknown";
}

SafetyLimiter::SafetyLimiter(const SafetyLimits& limits) {
    if (validate(limits, "safety limits").ok()) limits_ = limits;
}

Status SafetyLimiter::setLimits(const SafetyLimits& limits) {
    if (Status s = validate(limits, "safety limits"); !s) return s;
    limits_ = limits;
    return Status::success();
}

void SafetyLimiter::reset(const Pose& toolInBase, const Vector6d& velocityInBase) {
    last_ = RobotCommand{};
    if (isFinite(toolInBase)) last_.targetToolInBase = toolInBase;
    const bool finiteVelocity = velocityInBase.allFinite();
    lastLinearVelocity_ =
        finiteVelocity ? Eigen::Vector3d(velocityInBase.head<3>()) : Eigen::Vector3d::Zero();
    lastAngularVelocity_ =
        finiteVelocity ? Eigen::Vector3d(velocityInBase.tail<3>()) : Eigen::Vector3d::Zero();
    clampNorm(lastLinearVelocity_, limits_.maxLinearSpeed);
    clampNorm(lastAngularVelocity_, limits_.maxAngularSpeed);
    last_.velocityFeedForward << lastLinearVelocity_, lastAngularVelocity_;
    initialised_ = isFinite(toolInBase);
}

double SafetyLimiter::sanitiseDt(double dt) const {
    if (!std::isfinite(dt)) return kMinDtS;
    return std::clamp(dt, kMinDtS, kMaxDtS);
}

bool SafetyLimiter::insideBox(const Eigen::Vector3d& p) const {
    return (p.array() >= limits_.workspaceMin.array()).all() &&
           (p.array() <= limits_.workspaceMax.array()).all();
}

Eigen::Vector3d SafetyLimiter::limitLinear(const Eigen::Vector3d& desired, double dt) {
    const Eigen::Vector3d last = last_.targetToolInBase.translation();
    const Eigen::Vector3d target =
        desired.cwiseMax(limits_.workspaceMin).cwiseMin(limits_.workspaceMax);
    if (target != desired) note(LimitReason::Workspace);

    Eigen::Vector3d v = (target - last) / dt;
    if (clampNorm(v, limits_.maxLinearSpeed)) note(LimitReason::LinearSpeed);
    // Brake before a wall rather than hit it: the box is a constraint on the whole trajectory.
    const double a = limits_.maxLinearAcceleration;
    for (int i = 0; i < 3; ++i) {
        const double room =
            v[i] > 0.0 ? limits_.workspaceMax[i] - last[i] : last[i] - limits_.workspaceMin[i];
        const double cap = brakingSpeed(room, a, dt);
        if (std::abs(v[i]) > cap) {
            v[i] = std::copysign(cap, v[i]);
            note(LimitReason::Workspace);
        }
    }
    Eigen::Vector3d dv = v - lastLinearVelocity_;
    if (clampNorm(dv, a * dt)) note(LimitReason::LinearAcceleration);
    v = lastLinearVelocity_ + dv;
    Eigen::Vector3d step = v * dt;
    if (clampNorm(step, limits_.maxLinearStepPerTick)) note(LimitReason::LinearStep);
    return step;
}

Eigen::Vector3d SafetyLimiter::limitAngular(const Eigen::Matrix3d& desired, double dt) {
    const Eigen::Matrix3d& last = last_.targetToolInBase.linear();
    const Eigen::AngleAxisd delta(desired * last.transpose());  // base-frame rotation
    Eigen::Vector3d w = delta.axis() * (delta.angle() / dt);
    if (clampNorm(w, limits_.maxAngularSpeed)) note(LimitReason::AngularSpeed);
    Eigen::Vector3d dw = w - lastAngularVelocity_;
    if (clampNorm(dw, limits_.maxAngularAcceleration * dt)) note(LimitReason::AngularAcceleration);
    w = lastAngularVelocity_ + dw;
    Eigen::Vector3d step = w * dt;
    if (clampNorm(step, limits_.maxAngularStepPerTick)) note(LimitReason::AngularStep);
    return step;
}

RobotCommand SafetyLimiter::finish(double timestampS, const Eigen::Vector3d& linearStep,
                                   const Eigen::Vector3d& angularStep, double dt) {
    const Eigen::Vector3d last = last_.targetToolInBase.translation();
    Eigen::Vector3d p = last + linearStep;
    // Only reachable through rounding, or when the box shrank under a moving robot.
    if (insideBox(last) && !insideBox(p)) {
        p = p.cwiseMax(limits_.workspaceMin).cwiseMin(limits_.workspaceMax);
        note(LimitReason::Workspace);
    }
    RobotCommand out;
    out.timestampS = std::isfinite(timestampS) ? timestampS : last_.timestampS;
    out.targetToolInBase = Pose::Identity();
    out.targetToolInBase.translation() = p;
    const double angle = angularStep.norm();
    Eigen::Matrix3d r = last_.targetToolInBase.linear();
    if (angle > 0.0) r = Eigen::AngleAxisd(angle, angularStep / angle).toRotationMatrix() * r;
    // Re-orthonormalise so rounding never accumulates into a non-rotation.
    out.targetToolInBase.linear() = Eigen::Quaterniond(r).normalized().toRotationMatrix();
    lastLinearVelocity_ = (p - last) / dt;
    lastAngularVelocity_ = angularStep / dt;
    out.velocityFeedForward << lastLinearVelocity_, lastAngularVelocity_;

    if (lastReasons_ != 0) {
        ++clampedCommands_;
        for (int i = 0; i < kLimitReasonCount; ++i)
            if (lastReasons_ & (1u << i)) ++counts_[i];
    }
    last_ = out;
    return out;
}

RobotCommand SafetyLimiter::brake(double timestampS, double dt) {
    lastReasons_ = 0;
    return brakeFromLast(timestampS, dt);
}

RobotCommand SafetyLimiter::brakeFromLast(double timestampS, double dt) {
    dt = sanitiseDt(dt);
    Eigen::Vector3d v = towardZero(lastLinearVelocity_, limits_.maxLinearAcceleration * dt);
    const Eigen::Vector3d last = last_.targetToolInBase.translation();
    for (int i = 0; i < 3; ++i) {
        const double room =
            v[i] > 0.0 ? limits_.workspaceMax[i] - last[i] : last[i] - limits_.workspaceMin[i];
        if (std::abs(v[i]) > std::max(room, 0.0) / dt)
            v[i] = std::copysign(std::max(room, 0.0) / dt, v[i]);
    }
    Eigen::Vector3d w = towardZero(lastAngularVelocity_, limits_.maxAngularAcceleration * dt);
    Eigen::Vector3d linearStep = v * dt;
    Eigen::Vector3d angularStep = w * dt;
    clampNorm(linearStep, limits_.maxLinearStepPerTick);
    clampNorm(angularStep, limits_.maxAngularStepPerTick);
    return finish(timestampS, linearStep, angularStep, dt);
}

RobotCommand SafetyLimiter::limit(const RobotCommand& desired, double dt) {
    lastReasons_ = 0;
    const bool finiteInput = isFinite(desired.targetToolInBase) &&
                             desired.velocityFeedForward.allFinite() &&
                             std::isfinite(desired.timestampS);
    if (!initialised_) {
        note(LimitReason::NotInitialised);
        if (!finiteInput) {
            note(LimitReason::NonFinite);
            reset(Pose::Identity());
            last_.targetToolInBase.translation() =
                0.5 * (limits_.workspaceMin + limits_.workspaceMax);
        } else {
            // No history to limit against: start from the desired pose, inside the box, at rest.
            Pose start = desired.targetToolInBase;
            start.translation() =
                start.translation().cwiseMax(limits_.workspaceMin).cwiseMin(limits_.workspaceMax);
            reset(start);
        }
        ++clampedCommands_;
        for (int i = 0; i < kLimitReasonCount; ++i)
            if (lastReasons_ & (1u << i)) ++counts_[i];
        last_.timestampS = finiteInput ? desired.timestampS : 0.0;
        return last_;
    }
    if (stopEngaged_) {
        note(LimitReason::Stop);
        return brakeFromLast(desired.timestampS, dt);
    }
    if (!finiteInput) {
        note(LimitReason::NonFinite);
        return brakeFromLast(desired.timestampS, dt);
    }
    dt = sanitiseDt(dt);
    const Eigen::Vector3d linearStep = limitLinear(desired.targetToolInBase.translation(), dt);
    const Eigen::Vector3d angularStep = limitAngular(desired.targetToolInBase.linear(), dt);
    return finish(desired.timestampS, linearStep, angularStep, dt);
}

}  // namespace vgr
