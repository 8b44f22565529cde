#include "core/calibration/CalibrationMove.h"

#include <algorithm>
#include <cmath>

namespace vgr::calib {

namespace {

// Minimum-jerk profile: 0 -> 1 with zero speed and acceleration at both ends; its peak speed
// is 1.875 times the mean, which the plan's durations allow for.
double minimumJerk(double s) {
    s = std::clamp(s, 0.0, 1.0);
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

constexpr double kPeakOverMeanSpeed = 1.875;

}  // namespace

const char* toString(HandEyeSequence::Phase phase) {
    switch (phase) {
        case HandEyeSequence::Phase::Moving:
            return "moving";
        case HandEyeSequence::Phase::Settling:
            return "settling";
        case HandEyeSequence::Phase::ReadyForSample:
            return "ready for sample";
        case HandEyeSequence::Phase::Returning:
            return "returning";
        case HandEyeSequence::Phase::Done:
            return "done";
        case HandEyeSequence::Phase::Stopped:
            return "stopped";
    }
    return "?";
}

HandEyeSequence::HandEyeSequence(const HandEyePosePlan& plan, const Pose& startFlangeInBase,
                                 double settleS)
    : plan_(plan), home_(startFlangeInBase), settleS_(settleS) {}

void HandEyeSequence::beginMove(double now, const Pose& from, const Pose& to, double durationS) {
    from_ = from;
    to_ = to;
    moveStartS_ = now;
    // The plan's duration is at the planned mean speed; the profile's peak is higher.
    moveDurationS_ = std::max(0.5, durationS * kPeakOverMeanSpeed);
}

bool HandEyeSequence::advanceToNextAccepted() {
    while (index_ < plan_.poses.size() && !plan_.poses[index_].accepted()) ++index_;
    return index_ < plan_.poses.size();
}

void HandEyeSequence::start(double now, const RobotState& state, SafetyLimiter& limiter) {
    limiter.clearStop();
    limiter.reset(state.toolInBase);
    index_ = 0;
    samplesTaken_ = 0;
    started_ = true;
    lastTickS_ = now;
    if (!advanceToNextAccepted()) {
        phase_ = Phase::Done;
        return;
    }
    phase_ = Phase::Moving;
    beginMove(now, state.toolInBase, plan_.poses[index_].flangeInBase,
              plan_.poses[index_].moveDurationS);
}

Pose HandEyeSequence::desired(double now) const {
    const double s = minimumJerk((now - moveStartS_) / moveDurationS_);
    Pose p = Pose::Identity();
    p.translation() = from_.translation() + s * (to_.translation() - from_.translation());
    p.linear() = Eigen::Quaterniond(from_.linear())
                     .slerp(s, Eigen::Quaterniond(to_.linear()))
                     .toRotationMatrix();
    return p;
}

RobotCommand HandEyeSequence::tick(double now, const RobotState& state, SafetyLimiter& limiter) {
    const double dt = now - lastTickS_;
    lastTickS_ = now;
    heldLastTick_ = false;
    const bool stale = now - state.timestampS > limiter.limits().robotStateHoldAgeS;
    if (phase_ == Phase::Stopped || !started_ || stale || !state.linkHealthy) {
        heldLastTick_ = phase_ != Phase::Stopped;
        // A hold freezes the move's clock, so that it resumes where it was.
        moveStartS_ += dt;
        phaseStartS_ += dt;
        return limiter.brake(now, dt);
    }
    switch (phase_) {
        case Phase::Moving:
        case Phase::Returning:
            if (now - moveStartS_ >= moveDurationS_) {
                if (phase_ == Phase::Returning) {
                    phase_ = Phase::Done;
                } else {
                    phase_ = Phase::Settling;
                    phaseStartS_ = now;
                }
            }
            break;
        case Phase::Settling:
            if (now - phaseStartS_ >= settleS_) phase_ = Phase::ReadyForSample;
            break;
        case Phase::ReadyForSample:
        case Phase::Done:
        case Phase::Stopped:
            break;
    }
    RobotCommand command;
    command.timestampS = now;
    command.targetToolInBase = desired(now);
    return limiter.limit(command, dt);
}

void HandEyeSequence::sampleTaken(double now) {
    if (phase_ != Phase::ReadyForSample) return;
    ++samplesTaken_;
    const Pose here = plan_.poses[index_].flangeInBase;
    ++index_;
    if (advanceToNextAccepted()) {
        phase_ = Phase::Moving;
        beginMove(now, here, plan_.poses[index_].flangeInBase, plan_.poses[index_].moveDurationS);
    } else {
        phase_ = Phase::Returning;
        beginMove(now, here, home_, plan_.returnDurationS);
    }
}

void HandEyeSequence::stop(SafetyLimiter& limiter) {
    limiter.engageStop();
    phase_ = Phase::Stopped;
}

}  // namespace vgr::calib
