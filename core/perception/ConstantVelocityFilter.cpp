#include "core/perception/ConstantVelocityFilter.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace vgr {

void ConstantVelocityFilter::configure(double accelerationNoiseMmS2, double measurementNoiseMm,
                                       double initialVelocitySigmaMmS) {
    q_ = accelerationNoiseMmS2 * accelerationNoiseMmS2;
    r_ = std::max(measurementNoiseMm, 1e-3) * std::max(measurementNoiseMm, 1e-3);
    v0_ = initialVelocitySigmaMmS;
}

void ConstantVelocityFilter::initialize(const Eigen::Vector3d& positionMm, double timeS) {
    x_.setZero();
    x_.head<3>() = positionMm;
    p_.setZero();
    p_.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() * r_;
    p_.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * (v0_ * v0_);
    timeS_ = timeS;
    initialized_ = true;
}

void ConstantVelocityFilter::applyCameraMotion(const Pose& currentInPrevious) {
    if (!initialized_ || !isFinite(currentInPrevious)) return;
    const Pose previousInCurrent = currentInPrevious.inverse();
    const Eigen::Matrix3d r = previousInCurrent.linear();
    x_.head<3>() = previousInCurrent * Eigen::Vector3d(x_.head<3>());
    x_.tail<3>() = r * Eigen::Vector3d(x_.tail<3>());
    Covariance t = Covariance::Zero();
    t.topLeftCorner<3, 3>() = r;
    t.bottomRightCorner<3, 3>() = r;
    p_ = t * p_ * t.transpose();
}

Eigen::Vector3d ConstantVelocityFilter::predict(double timeS) {
    const double dt = std::clamp(timeS - timeS_, 0.0, 10.0);
    if (dt > 0.0) {
        Covariance f = Covariance::Identity();
        f.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * dt;
        Covariance q = Covariance::Zero();
        const double dt2 = dt * dt, dt3 = dt2 * dt, dt4 = dt3 * dt;
        q.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() * (dt4 / 4.0 * q_);
        q.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * (dt3 / 2.0 * q_);
        q.bottomLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() * (dt3 / 2.0 * q_);
        q.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * (dt2 * q_);
        x_ = f * x_;
        p_ = f * p_ * f.transpose() + q;
    }
    timeS_ = std::max(timeS_, timeS);
    return x_.head<3>();
}

Eigen::Matrix3d ConstantVelocityFilter::innovationCovariance(const Eigen::Vector3d& sigmaMm) const {
    return p_.topLeftCorner<3, 3>() + Eigen::Matrix3d(sigmaMm.cwiseAbs2().asDiagonal());
}

bool ConstantVelocityFilter::update(const Eigen::Vector3d& z, const Eigen::Vector3d& sigmaMm) {
    if (!sigmaMm.allFinite()) return false;
    return update(z, Eigen::Matrix3d(sigmaMm.cwiseAbs2().asDiagonal()));
}

bool ConstantVelocityFilter::update(const Eigen::Vector3d& z, const Eigen::Matrix3d& r) {
    if (!z.allFinite() || !r.allFinite()) return false;
    const Eigen::Matrix3d s = p_.topLeftCorner<3, 3>() + r;
    const Eigen::Matrix<double, 6, 3> k = p_.leftCols<3>() * s.inverse();
    const State x = x_ + k * (z - x_.head<3>());
    Covariance ikh = Covariance::Identity();
    ikh.leftCols<3>() -= k;  // I - K H, with H = [I 0]
    // Joseph form keeps the covariance symmetric and positive under rounding.
    const Covariance p = ikh * p_ * ikh.transpose() +
                         k * r * k.transpose();
    if (!x.allFinite() || !p.allFinite()) return false;
    x_ = x;
    p_ = p;
    return true;
}

double ConstantVelocityFilter::positionSigmaMm() const {
    return std::sqrt(std::max({p_(0, 0), p_(1, 1), p_(2, 2)}));
}

}  // namespace vgr
