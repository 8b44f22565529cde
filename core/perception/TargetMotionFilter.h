#pragma once
// Kalman filter on the target's position in the camera frame (mm), with its velocity (mm/s) and
// acceleration (mm/s^2): the Singer model, in which the acceleration is a random process that
// fades with a time constant. A target on a curve (a turntable, the loop of the paper's plate)
// accelerates all the time; a velocity-only model then predicts along the tangent and its
// velocity lags the turn, which the robot feels as a lag that grows with speed squared.
//
// How hard the acceleration may change grows with the target's speed: on a path whose bends
// have curvature k, a target at speed v accelerates by v^2 k, so a target five times as fast
// turns 25 times as hard through the same bend. One fixed level is a compromise: low, it lags
// the corners of a fast loop (the robot trails outside them); high, it passes the measurement
// noise into a slow target's velocity (the robot jitters).
//
// While no position arrives (the target hidden), the acceleration fades, so a coasting
// prediction bends less and less instead of extrapolating a stale turn without end; a target
// that has turned steadily for the last second (a turntable) coasts along its arc instead.
//
// Because the camera rides on the robot, the state is moved into each new camera frame when the
// camera's own motion between frames is known: velocity and acceleration are then the target's
// own motion, in camera axes.

#include "core/geometry/Pose.h"

#include <Eigen/Core>

#include <array>
#include <cmath>

namespace vgr {

class TargetMotionFilter {
  public:
    using State = Eigen::Matrix<double, 9, 1>;  // position, velocity, acceleration
    using Covariance = Eigen::Matrix<double, 9, 9>;

    struct Settings {
        // The target's acceleration as a random process: its typical size (1 sigma) at rest,
        // growing with the speed squared times a curvature, and how long it lasts. The paper's
        // plate on its loop accelerates at up to 270 mm/s^2 at 100 mm/s and 6800 mm/s^2 at
        // 500 mm/s, and through the loop's tightest bend (37 mm radius) that changes within a
        // tenth of a second; a hand-moved plate changes its acceleration within a few tenths of
        // a second. Larger values follow a turn sooner and pass more measurement noise. The
        // curvature was swept on the paper-tracking loop (0.04 to 0.12 per mm at 100 and
        // 500 mm/s): 0.07 leaves the slow target as steady as a fixed level does and halves the
        // fast target's lag.
        double accelerationSigmaMmS2 = 1500.0;
        double curvatureSigmaPerMm = 0.07;
        double accelerationTimeS = 0.3;
        double measurementNoiseMm = 1.5;  // position measurement noise (1 sigma)
        double initialVelocitySigmaMmS = 150.0;
        // Coasting along an arc needs a turn this steady: the turn rates of the two halves of
        // the last second may differ by this fraction of the rate, the speed by this fraction.
        double steadyTurnTolerance = 0.3;
        // An arc starts from a clean view at most this old.
        double maxArcGapS = 0.6;
        // A measurement further than this from the prediction (in sigmas of their combined
        // uncertainty) is taken as one on the gate would be (update()).
        double outlierGateSigma = 5.0;
    };
    void configure(const Settings& settings);
    // A fixed acceleration level (no curvature term).
    void configure(double accelerationSigmaMmS2, double accelerationTimeS,
                   double measurementNoiseMm, double initialVelocitySigmaMmS);
    void initialize(const Eigen::Vector3d& positionMm, double timeS);
    bool initialized() const { return initialized_; }

    // Re-expresses the state in the current camera frame. `currentInPrevious` is the pose of the
    // current camera frame in the previous one (the camera's own motion).
    void applyCameraMotion(const Pose& currentInPrevious);

    // The target is coasting (hidden, or its position not measured). A target that had turned
    // steadily for a second up to its last clean view keeps turning: it is predicted along its
    // arc at its speed, from that view, until a measurement knows its position better than the
    // arc does. Otherwise its
    // acceleration is set to zero and made unknown again: at 30 frames/s an acceleration
    // estimate carries noise of a few hundred mm/s^2, harmless over the servo's 70 ms horizon
    // but 15 mm after half a second of coasting.
    void forgetAcceleration();
    // Whether the target is coasting along a steady turn (see forgetAcceleration).
    bool coastingOnArc() const { return arc_.active; }

    // Predicts to `timeS` (never backwards). Returns the predicted position.
    Eigen::Vector3d predict(double timeS);
    // Whether a measurement saw the whole target: only such views enter the history that a
    // steady turn is judged from (a partial view's centre, even from its true edges, is not).
    enum class View { Clean, Partial };
    // Measurement update with a per-axis measurement sigma (mm); a partly hidden target's
    // centroid is biased in x and y, not in z. Returns false, and leaves the state, when the
    // update would not be finite.
    bool update(const Eigen::Vector3d& measuredMm, const Eigen::Vector3d& sigmaMm, View view);
    // Without a view: a measurement with the configured noise on every axis is a clean view.
    bool update(const Eigen::Vector3d& measuredMm, const Eigen::Vector3d& sigmaMm);
    // The same with a full measurement covariance (mm^2): an estimate constrained along one
    // direction of the target only.
    bool update(const Eigen::Vector3d& measuredMm, const Eigen::Matrix3d& covarianceMm2,
                View view = View::Partial);
    bool update(const Eigen::Vector3d& measuredMm) {
        return update(measuredMm, measurementSigma(), View::Clean);
    }
    Eigen::Vector3d measurementSigma() const {
        return Eigen::Vector3d::Constant(settings_.measurementNoiseMm);
    }

    // Whether the last update's measurement lay beyond the outlier gate (and was taken only as
    // far as the gate): the tracker then reports the filter's x, y, not the measurement's.
    bool lastUpdateGated() const { return lastUpdateGated_; }

    Eigen::Vector3d position() const { return x_.head<3>(); }
    Eigen::Vector3d velocity() const { return x_.segment<3>(3); }
    Eigen::Vector3d acceleration() const { return x_.tail<3>(); }
    // 1-sigma position uncertainty (square root of the largest position variance).
    double positionSigmaMm() const;
    // Innovation covariance of a position measurement with the given sigma.
    Eigen::Matrix3d innovationCovariance(const Eigen::Vector3d& sigmaMm) const;
    double timeS() const { return timeS_; }

  private:
    // A steady turn: the axis and rate (rad/s) of the velocity's rotation, and the speed along
    // the axis, which a steady turn keeps (zero for a turntable: the motion stays in the plane
    // of the turn).
    struct Arc {
        bool active = false;
        Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
        double rate = 0.0;
        double axialSpeed = 0.0;
    };
    // The estimates after the clean measurements (the whole target seen) of the last two
    // seconds: a steady turn is one whose velocity turned at the same rate over both halves of
    // the second before the last clean view. A target sliding under an occluder is measured
    // with a growing bias first; its arc starts from the last clean view, not from that.
    struct CleanSample {
        double timeS = 0.0;
        Eigen::Vector3d position = Eigen::Vector3d::Zero();
        Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    };
    static constexpr int kHistory = 64;

    void predictSinger(double dt);
    void predictOnArc(double dt);
    const CleanSample* sampleNear(double timeS) const;
    const CleanSample* newestSample() const;
    void startArc(const Arc& arc, const CleanSample& from);
    // On an arc, the velocity along its axis is the turn's own: a measurement that constrains
    // only part of the position (a partly hidden target's height) must not tilt the turn.
    void holdArcAxialSpeed();
    Arc steadyTurn() const;

    Settings settings_;
    State x_ = State::Zero();
    Covariance p_ = Covariance::Identity();
    std::array<CleanSample, kHistory> history_{};
    int historySize_ = 0;
    int historyNext_ = 0;
    Arc arc_;
    double timeS_ = 0.0;
    bool lastUpdateGated_ = false;
    bool initialized_ = false;
};

}  // namespace vgr
