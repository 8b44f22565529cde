#include "TestPlant.h"

#include <algorithm>
#include <cmath>

namespace vgr::test {
namespace {

Eigen::Matrix3d expRotation(const Eigen::Vector3d& rv) {
    const double angle = rv.norm();
    if (angle < 1e-15) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, rv / angle).toRotationMatrix();
}

// Velocity toward `error` that a robot with these limits would take, then accelerated toward.
Eigen::Vector3d follow(const Eigen::Vector3d& error, const Eigen::Vector3d& velocity, double vmax,
                       double amax, double tau, double dt) {
    const double distance = error.norm();
    Eigen::Vector3d wanted = Eigen::Vector3d::Zero();
    if (distance > 1e-12) {
        const double speed = std::min({vmax, std::sqrt(2.0 * amax * distance), distance / tau});
        wanted = error / distance * speed;
    }
    Eigen::Vector3d dv = wanted - velocity;
    const double n = dv.norm();
    if (n > amax * dt) dv *= amax * dt / n;
    return velocity + dv;
}

}  // namespace

TestPlant::TestPlant(const PlantConfig& config, const Pose& initialTool, TargetTrajectory target)
    : config_(config),
      target_(std::move(target)),
      tool_(initialTool),
      activeTarget_(initialTool),
      rng_(config.seed) {
    capture();
}

Vector6d TestPlant::toolVelocity() const {
    Vector6d v;
    v << linearVelocity_, angularVelocity_;
    return v;
}

void TestPlant::sendCommand(const RobotCommand& command) {
    commands_.emplace_back(now_, command.targetToolInBase);
}

void TestPlant::advance(double durationS) {
    const int steps = static_cast<int>(std::lround(durationS / config_.simDtS));
    for (int i = 0; i < steps; ++i) step();
}

void TestPlant::capture() {
    PlantObservation o;
    o.captureS = now_;
    o.targetInCamera = tool_.inverse(Eigen::Isometry) * target_(now_);
    o.toolAtCapture = tool_;
    // What a tracker's motion filter estimates: the target's own acceleration (base frame,
    // central difference of the trajectory), in camera axes.
    constexpr double h = 1e-3;
    const Eigen::Vector3d accelerationInBase =
        (target_(now_ + h).translation() - 2.0 * target_(now_).translation() +
         target_(now_ - h).translation()) /
        (h * h);
    o.accelerationInCamera = tool_.linear().transpose() * accelerationInBase;
    if (config_.positionNoiseMm > 0.0) {
        std::normal_distribution<double> noise(0.0, config_.positionNoiseMm);
        for (int i = 0; i < 3; ++i) o.targetInCamera.translation()[i] += noise(rng_);
    }
    if (lastCaptured_) {
        const double dt = o.captureS - lastCaptured_->captureS;
        o.velocityInCamera.head<3>() =
            (o.targetInCamera.translation() - lastCaptured_->targetInCamera.translation()) / dt;
        o.velocityInCamera.tail<3>() =
            rotationVector(o.targetInCamera.linear() *
                           lastCaptured_->targetInCamera.linear().transpose()) /
            dt;
        o.toolVelocityAtCapture.head<3>() =
            (tool_.translation() - lastCaptured_->toolAtCapture.translation()) / dt;
        o.toolVelocityAtCapture.tail<3>() =
            rotationVector(tool_.linear() * lastCaptured_->toolAtCapture.linear().transpose()) / dt;
        o.velocityValid = true;
    }
    lastCaptured_ = o;
    std::uniform_real_distribution<double> delivery(config_.minDeliveryS, config_.maxDeliveryS);
    inFlight_.emplace_back(now_ + delivery(rng_), o);
}

void TestPlant::step() {
    const double dt = config_.simDtS;
    now_ += dt;

    while (!commands_.empty() && commands_.front().first + config_.robotLatencyS <= now_ + 1e-9) {
        activeTarget_ = commands_.front().second;
        commands_.pop_front();
    }
    linearVelocity_ = follow(activeTarget_.translation() - tool_.translation(), linearVelocity_,
                             config_.maxLinearSpeed, config_.maxLinearAcceleration,
                             config_.trackingTimeConstantS, dt);
    angularVelocity_ = follow(rotationVector(activeTarget_.linear() * tool_.linear().transpose()),
                              angularVelocity_, config_.maxAngularSpeed,
                              config_.maxAngularAcceleration, config_.trackingTimeConstantS, dt);
    tool_.translation() += linearVelocity_ * dt;
    tool_.linear() = Eigen::Quaterniond(expRotation(angularVelocity_ * dt) * tool_.linear())
                         .normalized()
                         .toRotationMatrix();

    const int frame = static_cast<int>(std::floor(now_ * config_.cameraFps + 1e-9));
    if (frame > frameIndex_) {
        frameIndex_ = frame;
        capture();
    }
    // Newest wins: a frame overtaken by a later one is dropped.
    for (auto it = inFlight_.begin(); it != inFlight_.end();) {
        if (it->first <= now_) {
            if (!delivered_ || it->second.captureS > delivered_->captureS) delivered_ = it->second;
            it = inFlight_.erase(it);
        } else {
            ++it;
        }
    }
}

}  // namespace vgr::test
