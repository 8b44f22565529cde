#pragma once
// Constant-velocity Kalman filter on the target's position in the camera frame (mm, mm/s),
// with white-noise acceleration. Because the camera rides on the robot, the state can be moved
// into the new camera frame when the camera's own motion between frames is known.

#include "core/geometry/Pose.h"

#include <Eigen/Core>

#include <cmath>

namespace vgr {

class ConstantVelocityFilter {
public:
    using State = Eigen::Matrix<double, 6, 1>;
    using Covariance = Eigen::Matrix<double, 6, 6>;

    void configure(double accelerationNoiseMmS2, double measurementNoiseMm,
                   double initialVelocitySigmaMmS);
    void initialize(const Eigen::Vector3d& positionMm, double timeS);
    bool initialized() const { return initialized_; }

    // Re-expresses the state in the current camera frame. `currentInPrevious` is the pose of the
    // current camera frame in the previous one (the camera's own motion).
    void applyCameraMotion(const Pose& currentInPrevious);

    // Predicts to `timeS` (never backwards). Returns the predicted position.
    Eigen::Vector3d predict(double timeS);
    // Measurement update with a per-axis measurement sigma (mm); a partly hidden target's
    // centroid is biased in x and y, not in z. Returns false, and leaves the state, when the
    // update would not be finite.
    bool update(const Eigen::Vector3d& measuredMm, const Eigen::Vector3d& sigmaMm);
    // The same with a full measurement covariance (mm^2): an estimate constrained along one
    // direction of the target only.
    bool update(const Eigen::Vector3d& measuredMm, const Eigen::Matrix3d& covarianceMm2);
    bool update(const Eigen::Vector3d& measuredMm) { return update(measuredMm, measurementSigma()); }
    Eigen::Vector3d measurementSigma() const { return Eigen::Vector3d::Constant(std::sqrt(r_)); }

    Eigen::Vector3d position() const { return x_.head<3>(); }
    Eigen::Vector3d velocity() const { return x_.tail<3>(); }
    // 1-sigma position uncertainty (square root of the largest position variance).
    double positionSigmaMm() const;
    // Innovation covariance of a position measurement with the given sigma.
    Eigen::Matrix3d innovationCovariance(const Eigen::Vector3d& sigmaMm) const;
    double timeS() const { return timeS_; }

private:
    State x_ = State::Zero();
    Covariance p_ = Covariance::Identity();
    double q_ = 800.0 * 800.0;
    double r_ = 1.5 * 1.5;
    double v0_ = 150.0;
    double timeS_ = 0.0;
    bool initialized_ = false;
};

}  // namespace vgr
