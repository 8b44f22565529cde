#include "core/geometry/Pose.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vgr {

Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
    return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r) {
    // ZYX Euler angles; near pitch = ±90° roll is set to zero and yaw absorbs the rest.
    const double sp = std::clamp(-r(2, 0), -1.0, 1.0);
    const double pitch = std::asin(sp);
    double roll, yaw;
    if (std::abs(sp) < 1.0 - 1e-12) {
        roll = std::atan2(r(2, 1), r(2, 2));
        yaw = std::atan2(r(1, 0), r(0, 0));
    } else {
        roll = 0.0;
        yaw = std::atan2(-r(0, 1), r(1, 1));
    }
    return {roll, pitch, yaw};
}

Pose poseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw) {
    Pose p = Pose::Identity();
    p.linear() = rotationFromRpy(roll, pitch, yaw);
    p.translation() = Eigen::Vector3d(x, y, z);
    return p;
}

Pose poseFromVector(const Vector6d& v) {
    return poseFromXyzRpy(v[0], v[1], v[2], v[3], v[4], v[5]);
}

Vector6d poseToVector(const Pose& p) {
    Vector6d v;
    v.head<3>() = p.translation();
    v.tail<3>() = rpyFromRotation(p.linear());
    return v;
}

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& r) {
    const Eigen::AngleAxisd aa(r);
    return aa.axis() * aa.angle();
}

double angularDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    return Eigen::AngleAxisd(a.transpose() * b).angle();
}

double wrapAngle(double a) {
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    a = std::fmod(a + std::numbers::pi, kTwoPi);
    if (a <= 0.0) a += kTwoPi;
    return a - std::numbers::pi;
}

bool isFinite(const Pose& p) { return p.matrix().allFinite(); }

}  // namespace vgr
