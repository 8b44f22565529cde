#include "core/perception/TargetMotionFilter.h"

#include "core/geometry/SteadyTurn.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace vgr {
namespace {

// Places the 3x3 block `b` times the identity at block (row, col) of a 9x9 matrix.
void setBlock(TargetMotionFilter::Covariance& m, int row, int col, double b) {
    m.block<3, 3>(3 * row, 3 * col) = Eigen::Matrix3d::Identity() * b;
}

// Below this speed the direction of motion is noise: no turn is measured.
constexpr double kMinTurnSpeedMmS = 30.0;
// A steady turn slower than this is a straight line over a coast's duration.
constexpr double kMinTurnRateRadS = 0.3;

}  // namespace

void TargetMotionFilter::configure(const Settings& settings) {
    settings_ = settings;
    settings_.accelerationSigmaMmS2 = std::max(settings.accelerationSigmaMmS2, 1e-6);
    settings_.curvatureSigmaPerMm = std::max(settings.curvatureSigmaPerMm, 0.0);
    settings_.accelerationTimeS = std::max(settings.accelerationTimeS, 1e-3);
    settings_.measurementNoiseMm = std::max(settings.measurementNoiseMm, 1e-3);
}

void TargetMotionFilter::configure(double accelerationSigmaMmS2, double accelerationTimeS,
                                   double measurementNoiseMm, double initialVelocitySigmaMmS) {
    Settings s;
    s.accelerationSigmaMmS2 = accelerationSigmaMmS2;
    s.curvatureSigmaPerMm = 0.0;
    s.accelerationTimeS = accelerationTimeS;
    s.measurementNoiseMm = measurementNoiseMm;
    s.initialVelocitySigmaMmS = initialVelocitySigmaMmS;
    configure(s);
}

void TargetMotionFilter::initialize(const Eigen::Vector3d& positionMm, double timeS) {
    const double r = settings_.measurementNoiseMm;
    const double v0 = settings_.initialVelocitySigmaMmS;
    const double a0 = settings_.accelerationSigmaMmS2;
    x_.setZero();
    x_.head<3>() = positionMm;
    p_.setZero();
    setBlock(p_, 0, 0, r * r);
    setBlock(p_, 1, 1, v0 * v0);
    setBlock(p_, 2, 2, a0 * a0);
    historySize_ = historyNext_ = 0;
    arc_ = Arc{};
    timeS_ = timeS;
    lastUpdateGated_ = false;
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
    for (int i = 0; i < historySize_; ++i) {
        history_[i].position = previousInCurrent * history_[i].position;
        history_[i].velocity = r * history_[i].velocity;
    }
    arc_.axis = r * arc_.axis;
}

const TargetMotionFilter::CleanSample* TargetMotionFilter::sampleNear(double timeS) const {
    const CleanSample* best = nullptr;
    for (int i = 0; i < historySize_; ++i)
        if (!best || std::abs(history_[i].timeS - timeS) < std::abs(best->timeS - timeS))
            best = &history_[i];
    return best && std::abs(best->timeS - timeS) < 0.1 ? best : nullptr;
}

const TargetMotionFilter::CleanSample* TargetMotionFilter::newestSample() const {
    return historySize_ > 0 ? &history_[(historyNext_ + kHistory - 1) % kHistory] : nullptr;
}

TargetMotionFilter::Arc TargetMotionFilter::steadyTurn() const {
    const CleanSample* newest = newestSample();
    if (!newest || timeS_ - newest->timeS > settings_.maxArcGapS) return {};
    const CleanSample* a = sampleNear(newest->timeS - 1.0);
    const CleanSample* b = sampleNear(newest->timeS - 0.5);
    if (!a || !b || b->timeS <= a->timeS + 0.2 || newest->timeS <= b->timeS + 0.2) return {};
    // The rotation (axis times rate) that took the velocity from one sample to the next.
    const auto turn = [](const CleanSample& from, const CleanSample& to) -> Eigen::Vector3d {
        if (from.velocity.norm() < kMinTurnSpeedMmS || to.velocity.norm() < kMinTurnSpeedMmS)
            return Eigen::Vector3d::Constant(NAN);
        const Eigen::Vector3d axis = from.velocity.cross(to.velocity);
        if (axis.norm() < 1e-12) return Eigen::Vector3d::Zero();
        const double angle = std::atan2(axis.norm(), from.velocity.dot(to.velocity));
        return axis.normalized() * angle / (to.timeS - from.timeS);
    };
    const Eigen::Vector3d first = turn(*a, *b), second = turn(*b, *newest);
    if (!first.allFinite() || !second.allFinite()) return {};
    const double rate = 0.5 * (first.norm() + second.norm());
    const double tolerance = settings_.steadyTurnTolerance;
    if (rate < kMinTurnRateRadS || (first - second).norm() > tolerance * rate) return {};
    const double speed = newest->velocity.norm();
    if (std::abs(speed - a->velocity.norm()) > tolerance * speed) return {};
    return {true, (first + second).normalized(), rate};
}

void TargetMotionFilter::startArc(const Arc& arc, const CleanSample& from) {
    // Restart the mean from the last clean view, carried along the arc to now; the uncertainty
    // is the current one (it has grown since).
    arc_ = arc;
    arc_.axialSpeed = from.velocity.dot(arc.axis);
    x_.head<3>() = from.position;
    x_.segment<3>(3) = from.velocity;
    x_.tail<3>() = arc.rate * arc.axis.cross(from.velocity);
    const double now = timeS_;
    const Covariance p = p_;
    timeS_ = from.timeS;
    predict(now);
    p_ = p;
}

void TargetMotionFilter::holdArcAxialSpeed() {
    if (!arc_.active) return;
    Eigen::Vector3d v = x_.segment<3>(3);
    v += (arc_.axialSpeed - v.dot(arc_.axis)) * arc_.axis;
    x_.segment<3>(3) = v;
    x_.tail<3>() = arc_.rate * arc_.axis.cross(v);
}

void TargetMotionFilter::forgetAcceleration() {
    if (!initialized_) return;
    if (arc_.active) return;
    if (const Arc arc = steadyTurn(); arc.active) {
        startArc(arc, *newestSample());
        return;
    }
    const double a0 = settings_.accelerationSigmaMmS2;
    x_.tail<3>().setZero();
    p_.bottomRows<3>().setZero();
    p_.rightCols<3>().setZero();
    setBlock(p_, 2, 2, a0 * a0);
}

void TargetMotionFilter::predictSinger(double dt) {
    // Singer transition: the acceleration decays as exp(-dt / tau).
    const double tau = settings_.accelerationTimeS;
    const double b = 1.0 / tau;
    const double e = std::exp(-b * dt);
    Covariance f = Covariance::Identity();
    setBlock(f, 0, 1, dt);
    setBlock(f, 0, 2, (b * dt - 1.0 + e) / (b * b));
    setBlock(f, 1, 2, (1.0 - e) / b);
    setBlock(f, 2, 2, e);
    // Process noise of white jerk with the Singer model's density 2 sigma^2 / tau; the
    // short-step form, exact enough at frame intervals and conservative over longer gaps.
    const double sigma = settings_.accelerationSigmaMmS2 +
                         settings_.curvatureSigmaPerMm * x_.segment<3>(3).squaredNorm();
    const double q = 2.0 * sigma * sigma / tau;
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

void TargetMotionFilter::predictOnArc(double dt) {
    // The uncertainty grows as the Singer model's does; the mean turns at the steady rate.
    holdArcAxialSpeed();
    const State before = x_;
    predictSinger(dt);
    const TurnMotion turn = turnAtSteadyRate(before.segment<3>(3), arc_.axis, arc_.rate, dt);
    x_.head<3>() = before.head<3>() + turn.displacement;
    x_.segment<3>(3) = turn.velocity;
    x_.tail<3>() = arc_.rate * arc_.axis.cross(turn.velocity);
}

Eigen::Vector3d TargetMotionFilter::predict(double timeS) {
    const double dt = std::clamp(timeS - timeS_, 0.0, 10.0);
    if (dt > 0.0) {
        if (arc_.active)
            predictOnArc(dt);
        else
            predictSinger(dt);
    }
    timeS_ = std::max(timeS_, timeS);
    return x_.head<3>();
}

Eigen::Matrix3d TargetMotionFilter::innovationCovariance(const Eigen::Vector3d& sigmaMm) const {
    return p_.topLeftCorner<3, 3>() + Eigen::Matrix3d(sigmaMm.cwiseAbs2().asDiagonal());
}

bool TargetMotionFilter::update(const Eigen::Vector3d& z, const Eigen::Vector3d& sigmaMm,
                                View view) {
    if (!sigmaMm.allFinite()) return false;
    return update(z, Eigen::Matrix3d(sigmaMm.cwiseAbs2().asDiagonal()), view);
}

bool TargetMotionFilter::update(const Eigen::Vector3d& z, const Eigen::Vector3d& sigmaMm) {
    const bool configured =
        (sigmaMm.array() - settings_.measurementNoiseMm).abs().maxCoeff() <= 1e-9;
    return update(z, sigmaMm, configured ? View::Clean : View::Partial);
}

bool TargetMotionFilter::update(const Eigen::Vector3d& z,
                                const Eigen::Matrix3d& measurementCovariance, View view) {
    if (!z.allFinite() || !measurementCovariance.allFinite()) return false;
    Eigen::Matrix3d r = measurementCovariance;
    Eigen::Matrix3d s = p_.topLeftCorner<3, 3>() + r;
    // A measurement far outside what the prediction allows (a partial view whose cut was taken
    // for a true edge, a blob that is the target merged with a neighbour) moves the estimate no
    // further than one on the gate would: its covariance is inflated until it sits on the gate
    // (a Huber-like robust update). Taken whole, one such view 47 mm off gave the velocity
    // 4000 mm/s, and the prediction ran off. A target that really moved so is followed within
    // a few frames, as the prediction's own uncertainty grows with each one not taken whole.
    const Eigen::Vector3d innovation = z - x_.head<3>();
    const double d2 = innovation.dot(s.ldlt().solve(innovation));
    const double gate2 = settings_.outlierGateSigma * settings_.outlierGateSigma;
    lastUpdateGated_ = std::isfinite(d2) && d2 > gate2;
    if (lastUpdateGated_) {
        r += (d2 / gate2 - 1.0) * s;
        s = p_.topLeftCorner<3, 3>() + r;
    }
    const Eigen::Matrix<double, 9, 3> k = p_.leftCols<3>() * s.inverse();
    const State x = x_ + k * (z - x_.head<3>());
    Covariance ikh = Covariance::Identity();
    ikh.leftCols<3>() -= k;  // I - K H, with H = [I 0 0]
    // Joseph form keeps the covariance symmetric and positive under rounding.
    const Covariance p = ikh * p_ * ikh.transpose() + k * r * k.transpose();
    if (!x.allFinite() || !p.allFinite()) return false;
    // A measurement that knows the position better than the coast's prediction ends the coast.
    if (arc_.active && r.trace() < p_.topLeftCorner<3, 3>().trace()) arc_ = Arc{};
    x_ = x;
    p_ = p;
    holdArcAxialSpeed();
    if (view == View::Clean) {
        history_[historyNext_] = {timeS_, position(), velocity()};
        historyNext_ = (historyNext_ + 1) % kHistory;
        historySize_ = std::min(historySize_ + 1, kHistory);
    }
    return true;
}

double TargetMotionFilter::positionSigmaMm() const {
    return std::sqrt(std::max({p_(0, 0), p_(1, 1), p_(2, 2)}));
}

}  // namespace vgr
