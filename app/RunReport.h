#pragma once
// The headless run's report, measured against the simulator's ground truth, as JSON:
// target lock and identity, errors (lateral, standoff, yaw, tilt), perception time, the step
// response (step mode), the path (contour mode) and what the safety layer did.

#include "core/control/StepMetrics.h"
#include "core/perception/TargetObservation.h"
#include "drivers/sim/SimCell.h"

#include <string>
#include <vector>

namespace vgr::app {

struct RunReportInput {
    std::string scenario;
    std::string mode;
    std::string gains;
    std::uint64_t seed = 0;
    double standoffMm = 0.0;
    double settleS = 0.0;  // errors are summarized from this long after tracking starts
};

class RunReport {
  public:
    explicit RunReport(RunReportInput input) : in_(std::move(input)) {}

    // Per frame, once tracking (or contour running) has started.
    void addFrame(const TargetObservation& obs, const sim::CellTruth& truth,
                  const std::string& targetName, double perceptionMs, bool pastSettle);
    // Contour mode: per frame while running, with the true surface under the optical axis.
    void addContourFrame(const sim::CellTruth& truth, const Eigen::Vector3d& startMm,
                         const Eigen::Vector3d& endMm, std::optional<double> trueRangeMm,
                         std::optional<double> trueTiltRad);
    void setStep(const std::string& axis, double amplitude, const StepMetrics& truthMetrics,
                 const StepMetrics& measuredMetrics);
    void setPathEnd(bool reachedEnd) { reachedEnd_ = reachedEnd; }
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

    std::string toJson() const;
    int identitySwitches() const { return identitySwitches_; }

  private:
    RunReportInput in_;
    int frames_ = 0;
    double simDurationS_ = 0.0;
    int trackedFrames_ = 0;
    int lockedFrames_ = 0;
    int lostEvents_ = 0;
    bool wasLost_ = false;
    int identitySwitches_ = 0;
    int wrongObjectFrames_ = 0;
    bool onWrongObject_ = false;
    std::vector<double> lateral_, standoff_, yawDeg_, tiltDeg_, perceptionMs_;
    std::vector<double> contourStandoff_, contourTiltDeg_, contourSpeed_, pathDeviation_;
    bool contour_ = false;
    Eigen::Vector3d lastAim_ = Eigen::Vector3d::Zero();
    double lastAimTimeS_ = 0.0;
    bool haveLastAim_ = false;
    bool reachedEnd_ = false;
    bool haveStep_ = false;
    std::string stepAxis_;
    double stepAmplitude_ = 0.0;
    StepMetrics stepTruth_, stepMeasured_;
    std::uint64_t clamped_ = 0, watchdogHolds_ = 0, robotClamped_ = 0;
    std::string finalStatus_;
};

}  // namespace vgr::app
