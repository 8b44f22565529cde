#pragma once
// What the GUI sees of the running cell, and the actions an operator can take. The GUI reads
// the newest snapshot on its own timer and sends actions as messages: every call here returns
// at once and never waits for a worker (the workers pick the actions up on their own threads).

#include "core/calibration/CalibrationMove.h"
#include "core/camera/Frame.h"
#include "core/control/Axis.h"
#include "core/control/PidGains.h"
#include "core/control/SafetyLimits.h"
#include "core/control/StepMetrics.h"
#include "core/robot/RobotTypes.h"

#include <opencv2/core/types.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vgr {

struct TargetObservation;  // core/perception/TargetObservation.h

enum class OperatorMode {
    Idle,
    Tracking,
    TargetLost,
    ContourApproach,  // moving over the start point, aligned with the path
    ContourRunning,
    StepTest,
    AutoTune,
    Calibrating,  // visiting the poses of a calibration plan, or one jog pose
    Fault,
};
const char* toString(OperatorMode mode);

struct LoopStats {
    double cameraFps = 0.0;
    double perceptionMs = 0.0;
    double controlRateHz = 0.0;
    double controlJitterMs = 0.0;
    double cameraToCommandLatencyMs = 0.0;
};

struct StepRun {
    int id = 0;
    Axis axis = Axis::X;
    double amplitude = 0.0;  // mm or rad
    double durationS = 0.0;
    bool complete = false;
    std::vector<ResponseSample> samples;
    StepMetrics metrics;
};

struct AutotuneRun {
    Axis axis = Axis::X;
    double progress = 0.0;  // 0..1
    bool complete = false;
    std::string message;  // why it failed, when it did
    PidGains proposed;
    double ultimateGain = 0.0;
    double ultimatePeriodS = 0.0;
    std::vector<ResponseSample> predictedStep;  // the proposed gains on the identified model
};

struct ContourPoints {
    cv::Point2i startPx;
    cv::Point2i endPx;
    bool hasEnd = false;
    bool operator==(const ContourPoints&) const = default;
};

// The calibration motion the control thread runs (OperatorSession::startCalibrationMoves): the
// GUI takes a sample when the robot stands at a pose, once per (planId, samplesTaken).
struct CalibrationMotion {
    std::uint64_t planId = 0;  // 0: no plan was started yet
    calib::HandEyeSequence::Phase phase = calib::HandEyeSequence::Phase::Stopped;
    std::size_t poseIndex = 0;  // into the plan's poses
    std::size_t samplesTaken = 0;
    // When the robot came to rest at the current pose (the control clock); a frame taken
    // before it may show the robot still moving. Negative while not ready.
    double readySinceS = -1.0;
    bool readyForSample() const {
        return phase == calib::HandEyeSequence::Phase::ReadyForSample && readySinceS >= 0.0;
    }
};

// How much of the last second the watchdog held the robot for stale data, and why: a run that
// holds often crawls or stands still while its mode still says running.
struct HoldSummary {
    double fraction = 0.0;    // of the control ticks, over about the last second
    bool robotState = false;  // the robot's state was stale (else the camera's data)
    double lastAgeMs = 0.0;   // age of the stale data at the last hold
    double limitMs = 0.0;     // the hold age it exceeded
};

struct SessionSnapshot {
    OperatorMode mode = OperatorMode::Idle;
    std::string statusText;  // reason when lost or faulted; else a short description
    std::shared_ptr<const Frame> frame;
    Intrinsics intrinsics;
    // Where the loops hold a target in the left image (ControlStage::defaultSetpoints): the
    // crosshair.
    std::optional<cv::Point2d> holdPointPx;
    Eigen::Vector3d heldAtMm = Eigen::Vector3d::Zero();  // the same in the camera frame
    std::shared_ptr<const TargetObservation> observation;
    RobotState robot;
    RobotLinkStatus link;  // empty protocol: the driver reports no link
    LoopStats stats;
    std::optional<ContourPoints> contour;
    std::shared_ptr<const StepRun> stepRun;          // the running or last step test
    std::shared_ptr<const AutotuneRun> autotuneRun;  // the running or last auto-tune
    std::uint64_t clampedCommands = 0;
    std::uint64_t watchdogHolds = 0;
    HoldSummary holds;
    CalibrationMotion calibration;
};

class OperatorSession {
  public:
    virtual ~OperatorSession() = default;

    virtual std::shared_ptr<const SessionSnapshot> snapshot() const = 0;

    virtual void selectTarget(cv::Point2i pixel) = 0;  // track mode; starts per settings
    virtual void startTracking() = 0;                  // when selection does not start it
    virtual void setContourPoints(const ContourPoints& points) = 0;
    virtual void startContour() = 0;
    virtual void startStepTest(Axis axis, double amplitude, double durationS) = 0;
    virtual void startAutotune(Axis axis) = 0;
    // Calibration motion: the robot visits the plan's accepted poses one after the other
    // through the same safety limiter as every mode, and waits at each until
    // calibrationSampleTaken(); after the last it returns to where it started. A plan of one
    // pose is a jog: the robot stays there. stop() ends it at once.
    virtual void startCalibrationMoves(std::shared_ptr<const calib::HandEyePosePlan> plan) = 0;
    virtual void calibrationSampleTaken() = 0;
    // The limits every command is held to (a calibration plan is checked against them).
    virtual SafetyLimits safetyLimits() const = 0;
    virtual void stop() = 0;  // operator stop: reaches the robot within one control period

    virtual GainProfile gains() const = 0;
    virtual void setGains(const GainProfile& profile) = 0;
};

}  // namespace vgr
