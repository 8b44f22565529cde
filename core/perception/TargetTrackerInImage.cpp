// TargetTracker, the part that works in the left image alone: its appearance kept from clean
// views, and its centre found from it where depth cannot see the target (ImageReacquirer).

#include "core/perception/TargetTracker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vgr {

void TargetTracker::rememberAppearance(const Frame& frame, const TargetObservation& obs) {
    lastCleanViewS_ = obs.timestampS;
    const double z = obs.pose.translation().z();
    if (!intrinsics_ || !config_.imageReacquire.enabled || !(z > 0.0)) return;
    imageReacquirer_.remember(frame.left, obs.centroidPx, obs.yawRad,
                              sizeMm_.y() * intrinsics_->fx / z, z);
}

std::optional<TargetTracker::ImagePosition> TargetTracker::matchInImage(const Frame& frame,
                                                                        double depthMm,
                                                                        bool onlyWithoutDepth) {
    const ImageReacquireSettings& settings = config_.imageReacquire;
    if (!settings.enabled || !intrinsics_ || !imageReacquirer_.hasAppearance()) return std::nullopt;
    const Intrinsics& k = *intrinsics_;
    const Eigen::Vector3d p = reference_.positionMm;
    if (!(depthMm > 0.0) || !std::isfinite(p.x()) || !std::isfinite(p.y())) return std::nullopt;
    const cv::Point2d predictedPx(k.fx * p.x() / depthMm + k.cx, k.fy * p.y() / depthMm + k.cy);
    const double halfPx = reference_.halfDiagonalMm * k.fx / depthMm;
    const cv::Rect footprint = cv::Rect(cv::Point(static_cast<int>(predictedPx.x - halfPx),
                                                  static_cast<int>(predictedPx.y - halfPx)),
                                        cv::Point(static_cast<int>(predictedPx.x + halfPx),
                                                  static_cast<int>(predictedPx.y + halfPx))) &
                               cv::Rect(0, 0, frame.cloud.cols, frame.cloud.rows);
    if (footprint.area() < halfPx * halfPx) return std::nullopt;  // mostly out of view
    if (onlyWithoutDepth) {
        // Only where depth has nothing at the predicted footprint (no stereo partner, a hole):
        // a nearer occluder has depth, and an identical plate over the target looks the same.
        int valid = 0;
        for (int v = footprint.y; v < footprint.y + footprint.height; ++v) {
            const cv::Vec3f* row = frame.cloud.ptr<cv::Vec3f>(v);
            for (int u = footprint.x; u < footprint.x + footprint.width; ++u)
                if (row[u][2] > 0.0f && std::isfinite(row[u][2])) ++valid;
        }
        if (valid > settings.maxDepthShare * footprint.area()) return std::nullopt;
    }
    // The same gate as a depth candidate's (TargetAssociator): never as far as a twin.
    const double gateMm = std::hypot(config_.gates.positionMm,
                                     std::min(3.0 * reference_.sigmaMm, reference_.halfDiagonalMm));
    const auto match = imageReacquirer_.find(frame.left, predictedPx, lastYawRad_, depthMm,
                                             gateMm * k.fx / depthMm, settings.minScore);
    if (!match) return std::nullopt;
    ImagePosition r;
    r.centrePx = match->centrePx;
    r.score = match->score;
    r.positionMm = Eigen::Vector3d((match->centrePx.x - k.cx) * depthMm / k.fx,
                                   (match->centrePx.y - k.cy) * depthMm / k.fy, depthMm);
    r.sigmaXyMm = config_.filter.measurementNoiseMm + depthMm / k.fx;
    r.fromPredictionMm = (r.positionMm.head<2>() - p.head<2>()).norm();
    return r;
}

std::string TargetTracker::ImagePosition::summary() const {
    char buf[120];
    std::snprintf(buf, sizeof buf,
                  "its appearance in the left image (match %.2f, %.0f mm from "
                  "the prediction)",
                  score, fromPredictionMm);
    return buf;
}

bool TargetTracker::measureXyInImage(const Frame& frame, TargetObservation& obs) {
    const double z = obs.pose.translation().z();
    const auto m = matchInImage(frame, z, false);
    if (!m) return false;
    const double sigmaZ = config_.filter.measurementNoiseMm;
    filter_.update(m->positionMm, Eigen::Vector3d(m->sigmaXyMm, m->sigmaXyMm, sigmaZ),
                   TargetMotionFilter::View::Partial);
    obs.pose.translation() = Eigen::Vector3d(m->positionMm.x(), m->positionMm.y(), z);
    obs.quality.trusted[static_cast<int>(PoseAxis::X)] = true;
    obs.quality.trusted[static_cast<int>(PoseAxis::Y)] = true;
    obs.quality.positionSigmaMm = m->sigmaXyMm;
    obs.reason += "; partly without depth, centre from " + m->summary();
    return true;
}

bool TargetTracker::reacquireInImage(const Frame& frame, TargetObservation& obs) {
    const double z = reference_.positionMm.z();
    const auto m = matchInImage(frame, z, true);
    if (!m) return false;
    // x, y from the image at the track's depth; depth itself is not measured here.
    filter_.update(m->positionMm, Eigen::Vector3d(m->sigmaXyMm, m->sigmaXyMm, 1e5),
                   TargetMotionFilter::View::Partial);
    fillPredicted(obs, obs.timestampS);
    obs.pose.translation().head<2>() = m->positionMm.head<2>();
    obs.centroidPx = m->centrePx;
    obs.status = TargetStatus::Locked;
    obs.quality.trusted = {true, true, false, false, false, false};
    obs.quality.positionSigmaMm = m->sigmaXyMm;
    obs.quality.identityConfidence = 0.0;  // appearance alone does not tell twins apart
    obs.velocityMmS = filter_.velocity();
    obs.accelerationMmS2 = filter_.acceleration();
    obs.secondsSinceMeasured = 0.0;
    obs.reason =
        "depth has no data where it was predicted; x, y from " + m->summary() + ", depth predicted";
    lastCentroidPx_ = obs.centroidPx;
    return true;
}

}  // namespace vgr
