#pragma once
// Drives the robot through a hand-eye pose plan, one pose after the other: a smooth move
// (minimum-jerk profile over the planned duration), a settling wait, then a pause in which the
// caller takes the sample. Every command passes the caller's SafetyLimiter; a stale robot state
// holds the robot (a controlled stop) instead of moving on; stop() engages the limiter's
// operator stop at once, from any phase. Pure and allocation-free per tick: the control thread
// owns it.

#include "core/calibration/HandEyePoseGenerator.h"
#include "core/control/SafetyLimiter.h"
#include "core/robot/RobotTypes.h"

#include <cstddef>

namespace vgr::calib {

class HandEyeSequence {
  public:
    enum class Phase { Moving, Settling, ReadyForSample, Returning, Done, Stopped };

    // `plan` must outlive the sequence; its refused poses are skipped. `settleS`: wait after
    // each move before sampling.
    HandEyeSequence(const HandEyePosePlan& plan, const Pose& startFlangeInBase,
                    double settleS = 0.5);

    // Starts at `now` from where the robot is; resets the limiter to it.
    void start(double now, const RobotState& state, SafetyLimiter& limiter);
    // One control tick: the limited command to send. A robot state older than the limits'
    // robotStateHoldAgeS holds the robot.
    RobotCommand tick(double now, const RobotState& state, SafetyLimiter& limiter);
    // The caller took the sample at the current pose: go on to the next.
    void sampleTaken(double now);
    void stop(SafetyLimiter& limiter);

    Phase phase() const { return phase_; }
    std::size_t poseIndex() const { return index_; }  // index into the plan's poses
    std::size_t samplesTaken() const { return samplesTaken_; }
    bool heldLastTick() const { return heldLastTick_; }

  private:
    void beginMove(double now, const Pose& from, const Pose& to, double durationS);
    bool advanceToNextAccepted();
    Pose desired(double now) const;

    const HandEyePosePlan& plan_;
    Pose home_;
    double settleS_;
    Phase phase_ = Phase::Stopped;
    std::size_t index_ = 0;
    std::size_t samplesTaken_ = 0;
    Pose from_ = Pose::Identity(), to_ = Pose::Identity();
    double moveStartS_ = 0.0, moveDurationS_ = 1.0, phaseStartS_ = 0.0, lastTickS_ = 0.0;
    bool started_ = false;
    bool heldLastTick_ = false;
};

const char* toString(HandEyeSequence::Phase phase);

}  // namespace vgr::calib
