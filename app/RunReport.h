#pragma once
// The headless run's report, measured against the simulator's ground truth, as JSON:
// target lock and identity, errors (lateral, standoff, yaw, tilt), perception time, the step
// response (step mode), the path (contour mode) and what the safety layer did.
// A figure that was not measured is absent, and every statistic carries its sample count.

#include "core/control/StepMetrics.h"
#include "core/perception/TargetObservation.h"
#include "core/runtime/LatencyHistogram.h"
#include "drivers/sim/SimCell.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vgr::app {

struct RunReportInput {
    std::string scenario;
    std::string mode;
    std::string gains;
    std::uint64_t seed = 0;
    double standoffMm = 0.0;
    double settleS = 0.0;            // errors are summarized from this long after tracking starts
    bool tracksTarget = true;        // track and step modes follow a target; contour mode does not
    std::string clock = "lockstep";  // or "realtime": the arm and camera on their own threads
    // Contour mode: the run reached its end when the camera's optical axis, by the truth, meets
    // the surface this close to the end point.
    double endToleranceMm = 5.0;
};

// One camera frame once the target is tracked (track and step modes).
struct TrackedFrame {
    const TargetObservation* observation = nullptr;
    const sim::CellTruth* truth = nullptr;
    std::string targetName;
    std::optional<double> perceptionMs;  // absent when perception did not run on it
    bool pastSettle = false;             // errors are summarized from here on
    bool followingPrediction = false;    // control followed the track's prediction
    double centreXMm = 0.0;  // where across the optical axis control holds the target (x, mm)
    // The share of the target's top face the camera saw, by the truth (trueVisibleFraction).
    std::optional<double> trueVisibleFraction;
};

// One camera frame once a contour has started: the truth under the optical axis.
struct ContourFrame {
    const sim::CellTruth* truth = nullptr;
    Eigen::Vector3d startMm = Eigen::Vector3d::Zero();
    Eigen::Vector3d endMm = Eigen::Vector3d::Zero();
    std::optional<double> trueRangeMm;  // absent: the optical axis meets no surface
    std::optional<double> trueTiltRad;
    std::optional<double> perceptionMs;
    bool travelling = false;  // running along the path (not approaching, not settling)
};

class RunReport {
  public:
    explicit RunReport(RunReportInput input) : in_(std::move(input)) {}

    void addFrame(const TrackedFrame& f);
    void addContourFrame(const ContourFrame& f);
    void setStep(const std::string& axis, double amplitude, const StepMetrics& truthMetrics,
                 const StepMetrics& measuredMetrics);
    void setSafety(std::uint64_t clamped, std::uint64_t watchdogHolds, std::uint64_t robotClamped) {
        clamped_ = clamped;
        watchdogHolds_ = watchdogHolds;
        robotClamped_ = robotClamped;
    }
    void setDuration(double simS, int frames) {
        simDurationS_ = simS;
        frames_ = frames;
    }
    void setFinalStatus(const std::string& s) { finalStatus_ = s; }
    // Contour mode: the picked points as the camera put them in the base frame (through the
    // camera mount the loops were given) and as the truth has them. The travel is judged against
    // the true ones; how far the measured ones are off is the mount's error in the base frame.
    void setContourPicks(const Eigen::Vector3d& measuredStartMm,
                         const Eigen::Vector3d& measuredEndMm, const Eigen::Vector3d& trueStartMm,
                         const Eigen::Vector3d& trueEndMm) {
        pickErrorMm_ = {(measuredStartMm - trueStartMm).norm(), (measuredEndMm - trueEndMm).norm()};
    }
    // Capture of a frame to the first command computed from it, on the run's clock (the
    // simulated one in lockstep, where it counts the ticks a frame waits for the control tick).
    void setCaptureToCommand(const LatencyHistogram& latency) { captureToCommand_ = latency; }

    // Contour mode, by the truth: how far the surface point under the optical axis, on the last
    // frame that had one, is from the end point (and along the path: negative is short of it).
    std::optional<double> contourEndDistanceMm() const { return endDistanceMm_; }
    std::optional<double> contourEndOffsetMm() const { return endOffsetMm_; }
    bool contourReachedEnd() const;

    std::string toJson() const;
    int identitySwitches() const { return identitySwitches_; }

  private:
    RunReportInput in_;
    std::optional<std::pair<double, double>> pickErrorMm_;  // start, end
    int frames_ = 0;
    double simDurationS_ = 0.0;
    int framesSinceStart_ = 0;
    int trackedFrames_ = 0;   // the tracker had a track (measured or predicted)
    int measuredFrames_ = 0;  // Locked with x, y and z measured in this frame
    int predictedFrames_ = 0;
    int followingPredictionFrames_ = 0;
    int lostEvents_ = 0;
    bool wasLost_ = false;
    int identitySwitches_ = 0;
    int wrongObjectFrames_ = 0;
    bool onWrongObject_ = false;
    std::vector<double> lateral_, standoff_, yawDeg_, tiltDeg_, perceptionMs_, centreXMm_;
    std::vector<double> trueVisibleFraction_;
    int fullyHiddenFrames_ = 0;  // by the truth: none of the target's top face in view
    // Full hides (by the truth) and their re-acquisition: the time from the target coming back
    // into view to its first measured frame.
    int fullHides_ = 0;
    bool hidden_ = false;
    std::optional<double> backInViewS_;  // a hide ended here and is not yet re-acquired
    std::vector<double> reacquisitionS_;
    int notReacquired_ = 0;  // back in view and never measured again (closed at the next hide)
    double lastFrameS_ = 0.0;
    double yawSymmetryDeg_ = 180.0;  // the tracked outline's, for the yaw error
    std::vector<double> contourStandoff_, contourTiltDeg_, contourSpeed_, pathDeviation_;
    bool contour_ = false;
    int axisMissedSurfaceFrames_ = 0;
    Eigen::Vector3d lastAim_ = Eigen::Vector3d::Zero();
    double lastAimTimeS_ = 0.0;
    bool haveLastAim_ = false;
    std::optional<double> endOffsetMm_, endDistanceMm_;
    bool haveStep_ = false;
    std::string stepAxis_;
    double stepAmplitude_ = 0.0;
    StepMetrics stepTruth_, stepMeasured_;
    std::uint64_t clamped_ = 0, watchdogHolds_ = 0, robotClamped_ = 0;
    std::string finalStatus_;
    LatencyHistogram captureToCommand_{0.01, 1.0};
};

}  // namespace vgr::app
