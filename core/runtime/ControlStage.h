#pragma once
// The control side of the runtime: one call per control tick. It runs the operator's mode
// (track, contour, step test, relay auto-tune) on the newest observation and robot state, and
// returns at most one command, which has always passed the SafetyLimiter. Stale data holds or
// stops (StalenessWatchdog), a lost target holds and then stops (TargetLossPolicy), and an
// operator stop reaches the robot on the next tick. No allocation, I/O or logging in tick().

#include "core/control/PoseServo.h"
#include "core/control/RelayAutotuner.h"
#include "core/control/SafetyLimiter.h"
#include "core/control/StalenessWatchdog.h"
#include "core/control/StepTest.h"
#include "core/control/TargetLossPolicy.h"
#include "core/perception/TargetObservation.h"
#include "core/runtime/ContourGuide.h"
#include "core/runtime/OperatorSession.h"
#include "core/runtime/PoseHistory.h"

#include <memory>
#include <optional>
#include <string>

namespace vgr {

struct ControlSettings {
    double rateHz = 100.0;
    double standoffMm = 600.0;  // set distance from the lens to the target surface
    // The camera, when known (the cell loop sets it): a tracked target is then held where both
    // cameras see it whole (trackingCentreXMm below). Without it, on the optical axis.
    std::optional<Intrinsics> camera;
    // Contour following orbits the surface at its set distance, so a slope swings the tool by
    // the distance times the slope's angle: from 600 mm the car's windscreen (48 degrees) swings
    // it back and forth by 450 mm, into the arm's speed limit, and the image centre then sweeps
    // past the path. It runs closer.
    double contourStandoffMm = 350.0;
    double contourSpeedMmS = 50.0;
    double robotLatencyS = 0.030;    // command to motion, as the robot reports or is configured
    double stepSettleS = 1.0;        // held before a step, so the step starts from rest
    double approachLateralMm = 2.0;  // contour approach done within these errors...
    double approachStandoffMm = 3.0;
    double approachAngleRad = 0.035;
    double approachDwellS = 0.3;  // ...held this long
    // At the contour's end the loops go on this long with no motion along the path, finishing
    // the camera's turn about the end point before the stop: a stop mid-turn (the camera orbits
    // a curved surface at several times the path speed) swung the image centre 40 mm past it.
    double contourSettleS = 0.3;
    ServoOptions servo;
};

// Where tracking holds a target across the left camera's optical axis (x, mm), at distance
// `standoffMm`, for a target whose outline fits in a circle of `radiusMm`. Depth exists only
// where both cameras see: the left image's columns u < f B / z have no partner in the right one.
// A plate that fills half the image at 400 mm (90 mm baseline), held on the optical axis,
// reaches into that band and is measured only in part. So the target stays on the optical axis
// while it fits beside the band, and otherwise moves right just enough, at most to the stereo
// head's centre line (half the baseline: the middle of the overlap at any distance).
double trackingCentreXMm(const Intrinsics& camera, double standoffMm, double radiusMm);

struct ControlOutput {
    std::optional<RobotCommand> command;
    bool stopRobot = false;  // call Robot::stopNow()
};

class ControlStage {
  public:
    ControlStage(const GainProfile& gains, const SafetyLimits& limits,
                 const ControlSettings& settings, const PoseHistory& cameraPoses);

    // Mode changes; called on the control thread (the runtime forwards operator messages).
    void startTracking(const RobotState& robot, double nowS);
    void startContour(const ContourPath& path, const RobotState& robot, double nowS);
    void startStepTest(Axis axis, double amplitude, double durationS, const RobotState& robot,
                       double nowS);
    void startAutotune(Axis axis, const RobotState& robot, double nowS);
    // Calibration motion (OperatorSession::startCalibrationMoves); `plan` is kept while it runs.
    void startCalibrationMoves(std::shared_ptr<const calib::HandEyePosePlan> plan,
                               const RobotState& robot, double nowS);
    void calibrationSampleTaken(double nowS);
    const CalibrationMotion& calibrationMotion() const { return calibrationMotion_; }
    void operatorStop(const std::string& why = "stopped by the operator");
    void fault(const std::string& why);
    void setGains(const GainProfile& gains);
    const GainProfile& gains() const { return servo_.gains(); }

    ControlOutput tick(double nowS, const RobotState& robot,
                       const std::shared_ptr<const TargetObservation>& observation);

    OperatorMode mode() const { return mode_; }
    // The contour reached its end and the loops are settling the camera over it (still
    // ContourRunning, no motion along the path).
    bool contourSettling() const {
        return mode_ == OperatorMode::ContourRunning && contourEndSinceS_ >= 0.0;
    }
    const std::string& statusText() const { return status_; }
    // The last tick moved the robot on the track's prediction through a full hide of the
    // target (SafetyLimits::predictionFollowMaxS), not on a measurement.
    bool followingPrediction() const { return following_; }
    const ControlSettings& settings() const { return settings_; }
    // Where the loops hold the target in the current mode, at rest: x, y, standoff (mm), and
    // the angles (zero). Idle shows tracking's.
    Vector6d defaultSetpoints() const;
    // Where tracking holds the target across the optical axis now (trackingCentreXMm()).
    double trackingCentreXMm() const { return trackingCentreXMm_; }
    // Builds the step-test and auto-tune snapshots (allocates): call after the command has been
    // sent, at the GUI's rate, never inside tick().
    void refreshSnapshots(double nowS);
    // Shared snapshots for the GUI and reports; replaced (never mutated) when they change.
    std::shared_ptr<const StepRun> stepRun() const { return stepSnapshot_; }
    std::shared_ptr<const AutotuneRun> autotuneRun() const { return autotuneSnapshot_; }
    // When the running step test applied its step (on the control clock).
    std::optional<double> stepStartTime() const {
        return step_ && step_->started() ? std::optional(stepStartS_) : std::nullopt;
    }
    std::uint64_t clampedCommands() const { return limiter_.clampedCommands(); }
    std::uint64_t watchdogHolds() const { return watchdog_.holdTicks(); }
    const HoldSummary& holds() const { return holds_; }
    const SafetyLimiter& limiter() const { return limiter_; }
    const PoseServo& servo() const { return servo_; }
    const ContourGuide& contour() const { return contour_; }
    const ContourGuidance& lastGuidance() const { return guidance_; }

  private:
    void begin(OperatorMode mode, const RobotState& robot, double nowS, const char* status);
    ControlOutput holdOrStop(double nowS, double dt, WatchdogVerdict verdict,
                             const TargetObservation* observation);
    // A frame younger than this is the camera working (the observation may still be empty).
    static constexpr double kFreshFrameS = 0.25;
    ControlOutput stopNow(OperatorMode mode, const std::string& why);
    ControlOutput tickCalibration(double nowS, const RobotState& robot);
    void noteCalibrationPhase(double nowS);
    void endCalibration();
    void noteHold(WatchdogVerdict verdict, double observationAgeS, double robotAgeS, double dt);
    static constexpr double kHoldWindowS = 1.0;
    bool mayFollowPrediction(const TargetObservation& obs) const;
    bool buildServoInput(double nowS, const RobotState& robot, const TargetObservation& obs,
                         ServoInput& in);
    void recordStep(double nowS, const TargetObservation& obs, bool newObservation);
    void advanceAutotune(double nowS, double dt);
    void advanceContour(double nowS, const TargetObservation& obs, ServoInput& in);
    double dtSince(double nowS);

    ControlSettings settings_;
    double trackingCentreXMm_ = 0.0;
    HoldSummary holds_;
    const PoseHistory& cameraPoses_;
    PoseServo servo_;
    SafetyLimiter limiter_;
    StalenessWatchdog watchdog_;
    TargetLossPolicy lossPolicy_;
    ContourGuide contour_;
    ContourGuidance guidance_;
    std::optional<StepTest> step_;
    std::optional<RelayAutotuner> autotuner_;
    Axis autotuneAxis_ = Axis::X;
    double autotuneStartS_ = 0.0;
    OperatorMode mode_ = OperatorMode::Idle;
    std::string status_ = "idle: select a target";
    double lastTickS_ = -1.0;
    double modeStartS_ = 0.0;
    double approachGoodSinceS_ = -1.0;
    double contourEndSinceS_ = -1.0;  // when the running contour reached its end
    std::uint64_t lastObservationSeq_ = 0;
    double predictionFollowMaxS_ = 0.0;
    bool following_ = false;
    int stepRunId_ = 0;
    double stepStartS_ = 0.0;
    std::shared_ptr<const calib::HandEyePosePlan> calibrationPlan_;
    std::optional<calib::HandEyeSequence> calibration_;
    CalibrationMotion calibrationMotion_;
    std::shared_ptr<const StepRun> stepSnapshot_;
    std::shared_ptr<const AutotuneRun> autotuneSnapshot_;
};

}  // namespace vgr
