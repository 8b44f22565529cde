#include "drivers/sim/RobotDynamics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vgr::sim {

namespace {

// Near the target the tracker closes the error with this time constant (a stiff servo).
constexpr double kTrackingTimeConstantS = 0.02;
// The stopping law uses a margin below the true limit, so discrete steps never need more.
constexpr double kDecelerationMargin = 0.8;
// A command's feed-forward velocity extrapolates its pose for at most this long; after that
// the robot holds the last extrapolated pose instead of drifting on.
constexpr double kMaxExtrapolationS = 0.1;
constexpr std::size_t kMaxPending = 4096;
constexpr double kRestLinearMmS = 1e-3;
constexpr double kRestAngularRadS = 1e-5;

std::string format(const Eigen::Vector3d& v) {
    std::ostringstream s;
    s.precision(1);
    s << std::fixed << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
    return s.str();
}

Eigen::Vector3d limitNorm(const Eigen::Vector3d& v, double limit) {
    const double n = v.norm();
    return n > limit ? v * (limit / n) : v;
}

}  // namespace

RobotDynamics::RobotDynamics(const RobotModel& model)
    : model_(model), pose_(model.initialToolInBase) {}

double RobotDynamics::approachSpeed(double distance, double maxSpeed, double maxAccel) {
    const double a = kDecelerationMargin * maxAccel;
    const double tau = kTrackingTimeConstantS;
    // v = e / tau needs deceleration e / tau^2, within `a` up to e = a tau^2; beyond it the
    // braking curve sqrt(2 a (e - a tau^2 / 2)) joins it with the same value and slope.
    const double speed = distance <= a * tau * tau
                             ? distance / tau
                             : std::sqrt(2.0 * a * distance - a * a * tau * tau);
    return std::min(speed, maxSpeed);
}

RobotDynamics::Admission RobotDynamics::submit(const RobotCommand& command, double receivedS) {
    Admission result;
    if (!isFinite(command.targetToolInBase) || !command.velocityFeedForward.allFinite() ||
        !std::isfinite(command.timestampS)) {
        result.status = Status::failure(
            "simulated robot: command rejected: the target pose or "
            "its feed-forward velocity is not finite");
        return result;
    }
    const Eigen::Matrix3d r = command.targetToolInBase.linear();
    if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
        r.determinant() < 0.0) {
        result.status = Status::failure(
            "simulated robot: command rejected: the target "
            "orientation is not a rotation matrix");
        return result;
    }
    Queued q{receivedS + model_.latencyS, command};
    std::string reasons;
    const Eigen::Vector3d p = command.targetToolInBase.translation();
    const Eigen::Vector3d clampedP =
        p.cwiseMax(model_.workspaceMinMm).cwiseMin(model_.workspaceMaxMm);
    if (clampedP != p) {
        reasons += "target " + format(p) + " mm is outside the workspace box " +
                   format(model_.workspaceMinMm) + "-" + format(model_.workspaceMaxMm) +
                   " mm; clamped to " + format(clampedP);
        q.command.targetToolInBase.translation() = clampedP;
    }
    const Eigen::Vector3d v = command.velocityFeedForward.head<3>();
    const Eigen::Vector3d w = command.velocityFeedForward.tail<3>();
    if (v.norm() > model_.maxLinearSpeedMmS) {
        if (!reasons.empty()) reasons += "; ";
        reasons += "feed-forward speed " + std::to_string(static_cast<int>(v.norm())) +
                   " mm/s exceeds the limit of " +
                   std::to_string(static_cast<int>(model_.maxLinearSpeedMmS)) + " mm/s";
        q.command.velocityFeedForward.head<3>() = limitNorm(v, model_.maxLinearSpeedMmS);
    }
    if (w.norm() > model_.maxAngularSpeedRadS) {
        if (!reasons.empty()) reasons += "; ";
        reasons += "feed-forward angular speed exceeds the limit";
        q.command.velocityFeedForward.tail<3>() = limitNorm(w, model_.maxAngularSpeedRadS);
    }
    result.clamped = !reasons.empty();
    result.clampReason = reasons;
    if (pending_.size() >= kMaxPending) pending_.pop_front();
    pending_.push_back(q);
    braking_ = false;
    return result;
}

void RobotDynamics::brake() {
    pending_.clear();
    active_.reset();
    braking_ = true;
}

void RobotDynamics::brakeStep(double dt) {
    const double dv = model_.maxLinearAccelMmS2 * dt;
    const double n = linearVelocity_.norm();
    linearVelocity_ =
        n <= dv ? Eigen::Vector3d::Zero() : Eigen::Vector3d(linearVelocity_ * ((n - dv) / n));
    const double dw = model_.maxAngularAccelRadS2 * dt;
    const double m = angularVelocity_.norm();
    angularVelocity_ =
        m <= dw ? Eigen::Vector3d::Zero() : Eigen::Vector3d(angularVelocity_ * ((m - dw) / m));
}

void RobotDynamics::step(double startS, double dt) {
    while (!pending_.empty() && pending_.front().effectiveS <= startS + 1e-9) {
        active_ = pending_.front();
        pending_.pop_front();
    }
    if (braking_ || !active_) {
        brakeStep(dt);
    } else {
        const RobotCommand& c = active_->command;
        const double age = std::clamp(startS - active_->effectiveS, 0.0, kMaxExtrapolationS);
        const bool feedForward = startS - active_->effectiveS < kMaxExtrapolationS;
        const Eigen::Vector3d ffLinear = c.velocityFeedForward.head<3>();
        const Eigen::Vector3d ffAngular = c.velocityFeedForward.tail<3>();

        // Translation.
        const Eigen::Vector3d target = (c.targetToolInBase.translation() + ffLinear * age)
                                           .cwiseMax(model_.workspaceMinMm)
                                           .cwiseMin(model_.workspaceMaxMm);
        const Eigen::Vector3d e = target - pose_.translation();
        const double distance = e.norm();
        Eigen::Vector3d desired = feedForward ? ffLinear : Eigen::Vector3d::Zero();
        if (distance > 1e-12) {
            desired += e / distance *
                       approachSpeed(distance, model_.maxLinearSpeedMmS, model_.maxLinearAccelMmS2);
        }
        desired = limitNorm(desired, model_.maxLinearSpeedMmS);
        linearVelocity_ += limitNorm(desired - linearVelocity_, model_.maxLinearAccelMmS2 * dt);

        // Rotation, as a rotation vector in the base frame.
        Eigen::Matrix3d targetR = c.targetToolInBase.linear();
        if (ffAngular.norm() > 0.0) {
            const double angle = ffAngular.norm() * age;
            targetR = Eigen::AngleAxisd(angle, ffAngular.normalized()).toRotationMatrix() * targetR;
        }
        const Eigen::Vector3d er = rotationVector(targetR * pose_.linear().transpose());
        const double angleError = er.norm();
        Eigen::Vector3d desiredW = feedForward ? ffAngular : Eigen::Vector3d::Zero();
        if (angleError > 1e-12) {
            desiredW +=
                er / angleError *
                approachSpeed(angleError, model_.maxAngularSpeedRadS, model_.maxAngularAccelRadS2);
        }
        desiredW = limitNorm(desiredW, model_.maxAngularSpeedRadS);
        angularVelocity_ +=
            limitNorm(desiredW - angularVelocity_, model_.maxAngularAccelRadS2 * dt);
    }

    // Integrate; the workspace box is a hard wall as well.
    Eigen::Vector3d p = pose_.translation() + linearVelocity_ * dt;
    for (int k = 0; k < 3; ++k) {
        if (p[k] < model_.workspaceMinMm[k] || p[k] > model_.workspaceMaxMm[k]) {
            p[k] = std::clamp(p[k], model_.workspaceMinMm[k], model_.workspaceMaxMm[k]);
            linearVelocity_[k] = 0.0;
        }
    }
    pose_.translation() = p;
    const double angle = angularVelocity_.norm() * dt;
    if (angle > 0.0) {
        pose_.linear() =
            Eigen::AngleAxisd(angle, angularVelocity_.normalized()).toRotationMatrix() *
            pose_.linear();
        if (++stepsSinceOrthonormalize_ >= 1000) {
            pose_.linear() = Eigen::Quaterniond(pose_.linear()).normalized().toRotationMatrix();
            stepsSinceOrthonormalize_ = 0;
        }
    }
}

Vector6d RobotDynamics::velocity() const {
    Vector6d v;
    v.head<3>() = linearVelocity_;
    v.tail<3>() = angularVelocity_;
    return v;
}

bool RobotDynamics::atRest() const {
    return linearVelocity_.norm() < kRestLinearMmS && angularVelocity_.norm() < kRestAngularRadS;
}

}  // namespace vgr::sim
