#include "app/RunReport.h"

#include "core/runtime/RunStatistics.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vgr::app {

namespace {

using nlohmann::json;
constexpr double kDeg = 180.0 / std::numbers::pi;

json summary(const std::vector<double>& v) {
    const ErrorSummary s = summarizeMagnitudes(v);
    return json{{"rms", s.rms}, {"p95", s.p95}, {"max", s.max}, {"samples", s.count}};
}

json meanStd(const std::vector<double>& v) {
    if (v.empty()) return json{{"mean", 0.0}, {"std", 0.0}};
    double sum = 0.0;
    for (double x : v) sum += x;
    const double mean = sum / static_cast<double>(v.size());
    double var = 0.0;
    for (double x : v) var += (x - mean) * (x - mean);
    return json{{"mean", mean}, {"std", std::sqrt(var / static_cast<double>(v.size()))}};
}

json metricsJson(const StepMetrics& m) {
    return json{{"valid", m.valid},
                {"rise_time_s", m.riseTimeS},
                {"overshoot_pct", m.overshootPct},
                {"settling_time_s", m.settlingTimeS},
                {"steady_state_error", m.steadyStateError},
                {"iae", m.iae}};
}

// Which object's top face (with a margin) holds a base-frame point; empty if none.
const sim::ObjectTruth* objectUnder(const sim::CellTruth& truth, const Eigen::Vector3d& p) {
    const sim::ObjectTruth* best = nullptr;
    double bestHeight = 1e9;
    for (const auto& o : truth.objects) {
        const Eigen::Vector3d local = o.poseInBase.inverse() * p;
        constexpr double kMarginMm = 10.0;
        if (std::abs(local.x()) <= o.sizeMm.x() / 2 + kMarginMm &&
            std::abs(local.y()) <= o.sizeMm.y() / 2 + kMarginMm && std::abs(local.z()) < 25.0 &&
            std::abs(local.z()) < bestHeight) {
            best = &o;
            bestHeight = std::abs(local.z());
        }
    }
    return best;
}

}  // namespace

void RunReport::addFrame(const TargetObservation& obs, const sim::CellTruth& truth,
                         const std::string& targetName, double perceptionMs, bool pastSettle) {
    ++trackedFrames_;
    perceptionMs_.push_back(perceptionMs);
    if (obs.status == TargetStatus::Locked) ++lockedFrames_;
    const bool lost = obs.status == TargetStatus::Lost || obs.status == TargetStatus::NoTarget;
    if (lost && !wasLost_) ++lostEvents_;
    wasLost_ = lost;

    if (obs.measured()) {
        const Eigen::Vector3d seen = truth.cameraInBase * obs.pose.translation();
        const sim::ObjectTruth* under = objectUnder(truth, seen);
        const bool wrong = under != nullptr && under->name != targetName;
        if (wrong) ++wrongObjectFrames_;
        if (wrong && !onWrongObject_) ++identitySwitches_;
        if (under != nullptr) onWrongObject_ = wrong;
    }

    const sim::ObjectTruth* target = truth.find(targetName);
    if (!pastSettle || target == nullptr) return;
    const Pose inCamera = truth.cameraInBase.inverse() * target->poseInBase;
    const Eigen::Vector3d t = inCamera.translation();
    lateral_.push_back(std::hypot(t.x(), t.y()));
    standoff_.push_back(t.z() - in_.standoffMm);
    // Yaw: the target's long axis against the image x axis, modulo 180 degrees.
    const Eigen::Vector3d ax = inCamera.linear().col(0);
    double yaw = std::atan2(ax.y(), ax.x());
    while (yaw > std::numbers::pi / 2) yaw -= std::numbers::pi;
    while (yaw < -std::numbers::pi / 2) yaw += std::numbers::pi;
    yawDeg_.push_back(yaw * kDeg);
    // Tilt: the camera's optical axis against the target's inward normal.
    const double c = std::clamp(-inCamera.linear().col(2).z(), -1.0, 1.0);
    tiltDeg_.push_back(std::acos(c) * kDeg);
}

void RunReport::addContourFrame(const sim::CellTruth& truth, const Eigen::Vector3d& startMm,
                                const Eigen::Vector3d& endMm, std::optional<double> trueRangeMm,
                                std::optional<double> trueTiltRad) {
    contour_ = true;
    Eigen::Vector3d d = endMm - startMm;
    d.z() = 0.0;
    d.normalize();
    const Eigen::Vector3d side = d.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d axis = truth.cameraInBase.linear().col(2);
    const Eigen::Vector3d aim =
        truth.cameraInBase.translation() + axis * trueRangeMm.value_or(in_.standoffMm);
    pathDeviation_.push_back((aim - startMm).dot(side));
    // The speed that matters is the surface point's under the optical axis, along the path: the
    // tool itself swings further where it stays orthogonal to a slope.
    if (haveLastAim_ && truth.timeS > lastAimTimeS_)
        contourSpeed_.push_back((aim - lastAim_).norm() / (truth.timeS - lastAimTimeS_));
    lastAim_ = aim;
    lastAimTimeS_ = truth.timeS;
    haveLastAim_ = trueRangeMm.has_value();
    if (trueRangeMm) contourStandoff_.push_back(*trueRangeMm - in_.standoffMm);
    if (trueTiltRad) contourTiltDeg_.push_back(*trueTiltRad * kDeg);
}

void RunReport::setStep(const std::string& axis, double amplitude, const StepMetrics& truthMetrics,
                        const StepMetrics& measuredMetrics) {
    haveStep_ = true;
    stepAxis_ = axis;
    stepAmplitude_ = amplitude;
    stepTruth_ = truthMetrics;
    stepMeasured_ = measuredMetrics;
}

std::string RunReport::toJson() const {
    json r;
    r["scenario"] = in_.scenario;
    r["mode"] = in_.mode;
    r["gains"] = in_.gains;
    r["seed"] = in_.seed;
    r["sim_duration_s"] = simDurationS_;
    r["frames"] = frames_;
    r["standoff_setpoint_mm"] = in_.standoffMm;
    r["errors_from_s_after_start"] = in_.settleS;
    const double tracked = trackedFrames_ > 0 ? trackedFrames_ : 1;
    r["target"] = {{"locked_fraction", lockedFrames_ / tracked},
                   {"tracked_frames", trackedFrames_},
                   {"lost_events", lostEvents_},
                   {"identity_switches", identitySwitches_},
                   {"frames_on_wrong_object", wrongObjectFrames_}};
    if (contour_) {
        r["error"] = {{"standoff_mm", summary(contourStandoff_)},
                      {"tilt_deg", summary(contourTiltDeg_)},
                      {"lateral_mm", summary(pathDeviation_)},
                      {"yaw_deg", summary({})}};
        r["path"] = {{"reached_end", reachedEnd_},
                     {"speed_mm_s", meanStd(contourSpeed_)},
                     {"path_deviation_mm", summary(pathDeviation_)}};
    } else {
        r["error"] = {{"lateral_mm", summary(lateral_)},
                      {"standoff_mm", summary(standoff_)},
                      {"yaw_deg", summary(yawDeg_)},
                      {"tilt_deg", summary(tiltDeg_)}};
    }
    r["perception_ms"] = {{"median", percentile(perceptionMs_, 0.5)},
                          {"p99", percentile(perceptionMs_, 0.99)}};
    if (haveStep_) {
        json step = metricsJson(stepTruth_);
        step["axis"] = stepAxis_;
        const bool rotational = stepAxis_ == "roll" || stepAxis_ == "pitch" || stepAxis_ == "yaw";
        step[rotational ? "amplitude_deg" : "amplitude_mm"] = stepAmplitude_;
        step["measured_by_camera"] = metricsJson(stepMeasured_);
        r["step"] = step;
    }
    r["safety"] = {{"clamped_commands", clamped_},
                   {"robot_clamped_commands", robotClamped_},
                   {"watchdog_holds", watchdogHolds_}};
    r["final_status"] = finalStatus_;
    return r.dump(2);
}

}  // namespace vgr::app
