#pragma once
// Poses are Eigen::Isometry3d in millimetres and radians. Orientation as roll/pitch/yaw follows
// the robotics convention R = Rz(yaw) * Ry(pitch) * Rx(roll).

#include <Eigen/Geometry>

namespace vgr {

using Pose = Eigen::Isometry3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;  // x, y, z [mm], roll, pitch, yaw [rad]

Pose poseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);
Pose poseFromVector(const Vector6d& v);
Vector6d poseToVector(const Pose& p);  // roll/pitch/yaw in (-pi, pi]
Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw);
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r);

// Rotation vector (axis * angle) of a relative rotation, for small-angle errors and rates.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& r);
// Angle between two rotations, in radians.
double angularDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);
// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

bool isFinite(const Pose& p);

}  // namespace vgr
