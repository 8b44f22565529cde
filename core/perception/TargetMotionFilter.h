#pragma once
// Kalman filter on the target's position in the camera frame (mm), with its velocity (mm/s) and
// acceleration (mm/s^2): the Singer model, in which the acceleration is a random process that
// fades with a time constant. A target on a curve (a turntable, the loop of the paper's plate)
// accelerates all the time; a velocity-only model then predicts along the tangent and its
// velocity lags the turn, which the robot feels as a lag that grows with speed squared. While
// no position arrives (the target hidden), the acceleration fades, so a coasting prediction
// bends less and less instead of extrapolating a stale turn without end.
//
// Because the camera rides on the robot, the state is moved into each new camera frame when the
// camera's own motion between frames is known: velocity and acceleration are then the target's
// own motion, in camera axes.

#include "core/geometry/Pose.h"

#include <Eigen/Core>

#include <cmath>

namespace vgr {

class TargetMotionFilter {
  public:
    using State = Eigen::Matrix<double, 9, 1>;  // position, velocity, acceleration
    using Covariance = Eigen::Matrix<double, 9, 9>;

    // accelerationSigma: how hard the target typically accelerates (1 sigma, mm/s^2);
    // accelerationTimeS: how long an acceleration lasts (the Singer time constant).
    void configure(double accelerationSigmaMmS2, double accelerationTimeS,
                   double measurementNoiseMm, double initialVelocitySigmaMmS);
    void initialize(const Eigen::Vector3d& positionMm, double timeS);
    bool initialized() const { return initialized_; }

    // Re-expresses the state in the current camera frame. `currentInPrevious` is the pose of the
    // current camera frame in the previous one (the camera's own motion).
    void applyCameraMotion(const Pose& currentInPrevious);

    // The target is coasting (hidden, or its position not measured): its acceleration is set to
    // zero and made unknown again. At 30 frames/s an acceleration estimate carries noise of a
    // few hundred mm/s^2, harmless over the servo's 70 ms horizon but 15 mm after half a second
    // of coasting; a hidden target is predicted at constant velocity instead.
    void forgetAcceleration();

    // Predicts to `timeS` (never backwards). Returns the predicted position.
    Eigen::Vector3d predict(double timeS);
    // Measurement update with a per-axis measurement sigma (mm); a partly hidden target's
    // centroid is biased in x and y, not in z. Returns false, and leaves the state, when the
    // update would not be finite.
    bool update(const Eigen::Vector3d& measuredMm, const Eigen::Vector3d& sigmaMm);
    // The same with a full measurement covariance (mm^2): an estimate constrained along one
    // direction of the target only.
    bool update(const Eigen::Vector3d& measuredMm, const Eigen::Matrix3d& covarianceMm2);
    bool update(const Eigen::Vector3d& measuredMm) {
        return update(measuredMm, measurementSigma());
    }
    Eigen::Vector3d measurementSigma() const { return Eigen::Vector3d::Constant(std::sqrt(r_)); }

    Eigen::Vector3d position() const { return x_.head<3>(); }
    Eigen::Vector3d velocity() const { return x_.segment<3>(3); }
    Eigen::Vector3d acceleration() const { return x_.tail<3>(); }
    // 1-sigma position uncertainty (square root of the largest position variance).
    double positionSigmaMm() const;
    // Innovation covariance of a position measurement with the given sigma.
    Eigen::Matrix3d innovationCovariance(const Eigen::Vector3d& sigmaMm) const;
    double timeS() const { return timeS_; }

  private:
    State x_ = State::Zero();
    Covariance p_ = Covariance::Identity();
    double sigmaA_ = 1500.0;
    double tauA_ = 0.3;
    double r_ = 1.5 * 1.5;
    double v0_ = 150.0;
    double timeS_ = 0.0;
    bool initialized_ = false;
};

}  // namespace vgr
