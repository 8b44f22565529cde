#include "core/perception/TargetMotionFilter.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace vgr {
namespace {

// Places the 3x3 block `b` times the identity at block (row, col) of a 9x9 matrix.
void setBlock(TargetMotionFilter::Covariance& m, int row, int col, double b) {
    m.block<3, 3>(3 * row, 3 * col) = Eigen::Matrix3d::Identity() * b;
}

}  // namespace

void TargetMotionFilter::configure(double accelerationSigmaMmS2, double accelerationTimeS,
                                   double measurementNoiseMm, double initialVelocitySigmaMmS) {
    sigmaA_ = std::max(accelerationSigmaMmS2, 1e-6);
    tauA_ = std::max(accelerationTimeS, 1e-3);
    r_ = std::max(measurementNoiseMm, 1e-3) * std::max(measurementNoiseMm, 1e-3);
    v0_ = initialVelocitySigmaMmS;
}

void TargetMotionFilter::initialize(const Eigen::Vector3d& positionMm, double timeS) {
    x_.setZero();
    x_.head<3>() = positionMm;
    p_.setZero();
    setBlock(p_, 0, 0, r_);
    setBlock(p_, 1, 1, v0_ * v0_);
    setBlock(p_, 2, 2, sigmaA_ * sigmaA_);
    timeS_ = timeS;
    initialized_ = true;
}

void TargetMotionFilter::applyCameraMotion(const Pose& currentInPrevious) {
    if (!initialized_ || !isFinite(currentInPrevious)) return;
    const Pose previousInCurrent = currentInPrevious.inverse();
    const Eigen::Matrix3d r = previousInCurrent.linear();
    x_.head<3>() = previousInCurrent * Eigen::Vector3d(x_.head<3>());
    x_.segment<3>(3) = r * Eigen::Vector3d(x_.segment<3>(3));
    x_.tail<3>() = r * Eigen::Vector3d(x_.tail<3>());
    Covariance t = Covariance::Zero();
    for (int i = 0; i < 3; ++i) t.block<3, 3>(3 * i, 3 * i) = r;
    p_ = t * p_ * t.transpose();
}

void TargetMotionFilter::forgetAcceleration() {
    x_.tail<3>().setZero();
    p_.bottomRows<3>().setZero();
    p_.rightCols<3>().setZero();
    setBlock(p_, 2, 2, sigmaA_ * sigmaA_);
}

Eigen::Vector3d TargetMotionFilter::predict(double timeS) {
    const double dt = std::clamp(timeS - timeS_, 0.0, 10.0);
    if (dt > 0.0) {
        // Singer transition: the acceleration decays as exp(-dt / tau).
        const double b = 1.0 / tauA_;
        const double e = std::exp(-b * dt);
        Covariance f = Covariance::Identity();
        setBlock(f, 0, 1, dt);
        setBlock(f, 0, 2, (b * dt - 1.0 + e) / (b * b));
        setBlock(f, 1, 2, (1.0 - e) / b);
        setBlock(f, 2, 2, e);
        // Process noise of white jerk with the Singer model's density 2 sigma^2 / tau; the
        // short-step form, exact enough at frame intervals and conservative over longer gaps.
        const double q = 2.0 * sigmaA_ * sigmaA_ / tauA_;
        const double t2 = dt * dt, t3 = t2 * dt, t4 = t3 * dt, t5 = t4 * dt;
        Covariance qm = Covariance::Zero();
        setBlock(qm, 0, 0, q * t5 / 20.0);
        setBlock(qm, 0, 1, q * t4 / 8.0);
        setBlock(qm, 0, 2, q * t3 / 6.0);
        setBlock(qm, 1, 1, q * t3 / 3.0);
        setBlock(qm, 1, 2, q * t2 / 2.0);
        setBlock(qm, 2, 2, q * dt);
        qm.block<3, 3>(3, 0) = qm.block<3, 3>(0, 3);
        qm.block<3, 3>(6, 0) = qm.block<3, 3>(0, 6);
        qm.block<3, 3>(6, 3) = qm.block<3, 3>(3, 6);
        x_ = f * x_;
        p_ = f * p_ * f.transpose() + qm;
    }
    timeS_ = std::max(timeS_, timeS);
    return x_.head<3>();
}

Eigen::Matrix3d TargetMotionFilter::innovationCovariance(const Eigen::Vector3d& sigmaMm) const {
    return p_.topLeftCorner<3, 3>() + Eigen::Matrix3d(sigmaMm.cwiseAbs2().asDiagonal());
}

bool TargetMotionFilter::update(const Eigen::Vector3d& z, const Eigen::Vector3d& sigmaMm) {
    if (!sigmaMm.allFinite()) return false;
    return update(z, Eigen::Matrix3d(sigmaMm.cwiseAbs2().asDiagonal()));
}

bool TargetMotionFilter::update(const Eigen::Vector3d& z, const Eigen::Matrix3d& r) {
    if (!z.allFinite() || !r.allFinite()) return false;
    const Eigen::Matrix3d s = p_.topLeftCorner<3, 3>() + r;
    const Eigen::Matrix<double, 9, 3> k = p_.leftCols<3>() * s.inverse();
    const State x = x_ + k * (z - x_.head<3>());
    Covariance ikh = Covariance::Identity();
    ikh.leftCols<3>() -= k;  // I - K H, with H = [I 0 0]
    // Joseph form keeps the covariance symmetric and positive under rounding.
    const Covariance p = ikh * p_ * ikh.transpose() + k * r * k.transpose();
    if (!x.allFinite() || !p.allFinite()) return false;
    x_ = x;
    p_ = p;
    return true;
}

double TargetMotionFilter::positionSigmaMm() const {
    return std::sqrt(std::max({p_(0, 0), p_(1, 1), p_(2, 2)}));
}

}  // namespace vgr
