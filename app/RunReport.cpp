#include "app/RunReport.h"

#include "core/runtime/RunStatistics.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vgr::app {

namespace {

// The turn that leaves an object's outline unchanged: 90 degrees for a square (sides within 2 %),
// 180 for any other rectangle; none for a disc, whose outline has no axis (no yaw error then).
std::optional<double> yawSymmetryRad(const sim::ObjectTruth& object) {
    if (object.shape == sim::ObjectShape::Disc) return std::nullopt;
    const double a = object.sizeMm.x(), b = object.sizeMm.y();
    return std::abs(a - b) <= 0.02 * std::max(a, b) ? std::numbers::pi / 2 : std::numbers::pi;
}

// Whether a point (object frame) lies over an object's top face, `marginMm` beyond its outline.
bool overTopFace(const sim::ObjectTruth& o, const Eigen::Vector3d& local, double marginMm) {
    if (o.shape == sim::ObjectShape::Disc)
        return local.head<2>().norm() <= o.sizeMm.x() / 2 + marginMm;
    return std::abs(local.x()) <= o.sizeMm.x() / 2 + marginMm &&
           std::abs(local.y()) <= o.sizeMm.y() / 2 + marginMm;
}

using nlohmann::json;
constexpr double kDeg = 180.0 / std::numbers::pi;

// A statistic with its sample count; absent (the caller leaves it out) when nothing was sampled.
std::optional<json> summary(const std::vector<double>& v) {
    const ErrorSummary s = summarizeMagnitudes(v);
    if (s.count == 0) return std::nullopt;
    return json{{"rms", s.rms}, {"p95", s.p95}, {"max", s.max}, {"samples", s.count}};
}

std::optional<json> meanStd(const std::vector<double>& v) {
    if (v.empty()) return std::nullopt;
    double sum = 0.0;
    for (double x : v) sum += x;
    const double mean = sum / static_cast<double>(v.size());
    double var = 0.0;
    for (double x : v) var += (x - mean) * (x - mean);
    return json{{"mean", mean},
                {"std", std::sqrt(var / static_cast<double>(v.size()))},
                {"samples", v.size()}};
}

std::optional<json> medianP99(const std::vector<double>& v) {
    if (v.empty()) return std::nullopt;
    return json{
        {"median", percentile(v, 0.5)}, {"p99", percentile(v, 0.99)}, {"samples", v.size()}};
}

void putIf(json& into, const char* key, const std::optional<json>& value) {
    if (value) into[key] = *value;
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
        if (overTopFace(o, local, kMarginMm) && std::abs(local.z()) < 25.0 &&
            std::abs(local.z()) < bestHeight) {
            best = &o;
            bestHeight = std::abs(local.z());
        }
    }
    return best;
}

}  // namespace

void RunReport::addFrame(const TrackedFrame& f) {
    const TargetObservation& obs = *f.observation;
    const sim::CellTruth& truth = *f.truth;
    ++framesSinceStart_;
    if (f.perceptionMs) perceptionMs_.push_back(*f.perceptionMs);
    if (obs.hasPose()) ++trackedFrames_;
    // Locked means measured: the position came from this frame's data on all three axes, not
    // from the filter (a partly hidden target can be locked with x and y predicted).
    const bool positionMeasured =
        obs.status == TargetStatus::Locked && obs.quality.isTrusted(PoseAxis::X) &&
        obs.quality.isTrusted(PoseAxis::Y) && obs.quality.isTrusted(PoseAxis::Z);
    if (positionMeasured) ++measuredFrames_;
    if (obs.hasPose() && !positionMeasured) ++predictedFrames_;
    if (f.followingPrediction) ++followingPredictionFrames_;
    const bool lost = obs.status == TargetStatus::Lost || obs.status == TargetStatus::NoTarget;
    if (lost && !wasLost_) ++lostEvents_;
    wasLost_ = lost;

    if (obs.measured()) {
        const Eigen::Vector3d seen = truth.cameraInBase * obs.pose.translation();
        const sim::ObjectTruth* under = objectUnder(truth, seen);
        const bool wrong = under != nullptr && under->name != f.targetName;
        if (wrong) ++wrongObjectFrames_;
        if (wrong && !onWrongObject_) ++identitySwitches_;
        if (under != nullptr) onWrongObject_ = wrong;
    }

    lastFrameS_ = truth.timeS;
    if (f.trueVisibleFraction) {
        trueVisibleFraction_.push_back(*f.trueVisibleFraction);
        const bool hiddenNow = *f.trueVisibleFraction <= 0.0;
        if (hiddenNow) ++fullyHiddenFrames_;
        if (hiddenNow && !hidden_) {
            ++fullHides_;
            if (backInViewS_) ++notReacquired_;  // hidden again before it was found again
            backInViewS_.reset();
        }
        if (!hiddenNow && hidden_) backInViewS_ = truth.timeS;
        hidden_ = hiddenNow;
    }
    if (backInViewS_ && positionMeasured) {
        reacquisitionS_.push_back(truth.timeS - *backInViewS_);
        backInViewS_.reset();
    }

    const sim::ObjectTruth* target = truth.find(f.targetName);
    if (!f.pastSettle || target == nullptr) return;
    const Pose inCamera = truth.cameraInBase.inverse() * target->poseInBase;
    const Eigen::Vector3d t = inCamera.translation();
    lateral_.push_back(std::hypot(t.x() - f.centreXMm, t.y()));
    centreXMm_.push_back(f.centreXMm);
    standoff_.push_back(t.z() - in_.standoffMm);
    // Yaw: the target's long axis against the image x axis, modulo the outline's symmetry: a
    // rectangle looks the same turned by 180 degrees, a square by 90.
    const Eigen::Vector3d ax = inCamera.linear().col(0);
    if (const auto period = yawSymmetryRad(*target)) {
        yawSymmetryDeg_ = *period * kDeg;
        double yaw = std::atan2(ax.y(), ax.x());
        while (yaw > *period / 2) yaw -= *period;
        while (yaw < -*period / 2) yaw += *period;
        yawDeg_.push_back(yaw * kDeg);
    }
    // Tilt: the camera's optical axis against the target's inward normal.
    const double c = std::clamp(-inCamera.linear().col(2).z(), -1.0, 1.0);
    tiltDeg_.push_back(std::acos(c) * kDeg);
}

void RunReport::addContourFrame(const ContourFrame& f) {
    contour_ = true;
    const sim::CellTruth& truth = *f.truth;
    if (f.perceptionMs) perceptionMs_.push_back(*f.perceptionMs);
    if (!f.trueRangeMm) {
        // Nothing under the optical axis: no standoff, tilt or position to measure; counted.
        if (f.travelling) ++axisMissedSurfaceFrames_;
        haveLastAim_ = false;
        return;
    }
    Eigen::Vector3d d = f.endMm - f.startMm;
    d.z() = 0.0;
    const double lengthMm = d.norm();
    d.normalize();
    const Eigen::Vector3d side = d.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d axis = truth.cameraInBase.linear().col(2);
    const Eigen::Vector3d aim = truth.cameraInBase.translation() + axis * *f.trueRangeMm;
    endOffsetMm_ = (aim - f.startMm).dot(d) - lengthMm;
    endDistanceMm_ = (aim - f.endMm).norm();
    if (!f.travelling) {
        haveLastAim_ = false;
        return;
    }
    pathDeviation_.push_back((aim - f.startMm).dot(side));
    // The speed that matters is the surface point's under the optical axis, along the path: the
    // tool itself swings further where it stays orthogonal to a slope.
    if (haveLastAim_ && truth.timeS > lastAimTimeS_)
        contourSpeed_.push_back((aim - lastAim_).norm() / (truth.timeS - lastAimTimeS_));
    lastAim_ = aim;
    lastAimTimeS_ = truth.timeS;
    haveLastAim_ = true;
    contourStandoff_.push_back(*f.trueRangeMm - in_.standoffMm);
    if (f.trueTiltRad) contourTiltDeg_.push_back(*f.trueTiltRad * kDeg);
}

bool RunReport::contourReachedEnd() const {
    return endDistanceMm_ && *endDistanceMm_ <= in_.endToleranceMm;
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
    r["clock"] = in_.clock;
    r["sim_duration_s"] = simDurationS_;
    r["frames"] = frames_;
    r["standoff_setpoint_mm"] = in_.standoffMm;
    putIf(r, "centre_setpoint_x_mm", summary(centreXMm_));
    r["errors_from_s_after_start"] = in_.settleS;
    if (in_.tracksTarget) {
        json target{{"frames_since_start", framesSinceStart_},
                    {"tracked_frames", trackedFrames_},
                    {"measured_frames", measuredFrames_},
                    {"predicted_frames", predictedFrames_},
                    {"following_prediction_frames", followingPredictionFrames_},
                    {"lost_events", lostEvents_},
                    {"identity_switches", identitySwitches_},
                    {"frames_on_wrong_object", wrongObjectFrames_}};
        // The share of frames since tracking started whose position was measured.
        if (framesSinceStart_ > 0)
            target["locked_fraction"] = static_cast<double>(measuredFrames_) / framesSinceStart_;
        // How much of the target the camera could see, by the truth: a run whose target was
        // hidden in full is judged on re-acquisition, not on its errors.
        if (!trueVisibleFraction_.empty()) {
            target["true_visibility"] = {
                {"min_fraction",
                 *std::min_element(trueVisibleFraction_.begin(), trueVisibleFraction_.end())},
                {"frames_fully_hidden", fullyHiddenFrames_},
                {"frames_partly_hidden",
                 std::count_if(trueVisibleFraction_.begin(), trueVisibleFraction_.end(),
                               [](double v) { return v < 1.0; })},
                {"samples", trueVisibleFraction_.size()},
                {"full_hides", fullHides_}};
            json& v = target["true_visibility"];
            // A hide that ended less than a second before the run did is left open: too late
            // to call it lost.
            constexpr double kOpenS = 1.0;
            const bool lateOpen = backInViewS_ && lastFrameS_ - *backInViewS_ < kOpenS;
            v["not_reacquired"] = notReacquired_ + (backInViewS_ && !lateOpen ? 1 : 0);
            v["hidden_at_end"] = hidden_;
            v["open_at_end"] = lateOpen;
            putIf(v, "reacquisition_s", summary(reacquisitionS_));
        }
        r["target"] = target;
    }
    json error = json::object();
    if (contour_) {
        putIf(error, "standoff_mm", summary(contourStandoff_));
        putIf(error, "tilt_deg", summary(contourTiltDeg_));
        putIf(error, "lateral_mm", summary(pathDeviation_));
        json path{{"reached_end", contourReachedEnd()},
                  {"end_tolerance_mm", in_.endToleranceMm},
                  {"frames_axis_missed_surface", axisMissedSurfaceFrames_}};
        if (endDistanceMm_) path["end_distance_mm"] = *endDistanceMm_;
        if (endOffsetMm_) path["end_offset_along_path_mm"] = *endOffsetMm_;
        putIf(path, "speed_mm_s", meanStd(contourSpeed_));
        putIf(path, "path_deviation_mm", summary(pathDeviation_));
        // Without them the path is judged against the points as measured (not by the truth).
        path["judged_against"] = pickErrorMm_ ? "true picked points" : "measured picked points";
        if (pickErrorMm_) {
            path["picked_start_error_mm"] = pickErrorMm_->first;
            path["picked_end_error_mm"] = pickErrorMm_->second;
        }
        r["path"] = path;
    } else {
        putIf(error, "lateral_mm", summary(lateral_));
        putIf(error, "standoff_mm", summary(standoff_));
        putIf(error, "yaw_deg", summary(yawDeg_));
        if (!yawDeg_.empty()) error["yaw_symmetry_deg"] = yawSymmetryDeg_;
        putIf(error, "tilt_deg", summary(tiltDeg_));
    }
    if (!error.empty()) r["error"] = error;
    putIf(r, "perception_ms", medianP99(perceptionMs_));
    if (captureToCommand_.count() > 0)
        r["latency_ms"] = {{"capture_to_first_command",
                            {{"p50", captureToCommand_.percentileMs(0.5)},
                             {"p99", captureToCommand_.percentileMs(0.99)},
                             {"max", captureToCommand_.maxMs()},
                             {"count", captureToCommand_.count()}}},
                           {"clock", in_.clock}};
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
