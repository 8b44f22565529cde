// TargetTracker, the partly hidden target: the input of the partial-view locator, whether the
// chosen blob's outline is whole, the target's extents learnt from whole views, and its centre
// from the true edges of what is left of it.

#include "core/perception/OutlineWholeness.h"
#include "core/perception/TargetTracker.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace vgr {

namespace {

// The ring around an outline in which outlineIsWhole looks for what hides it: an occluder
// beside the target, or the stereo shadow's band (a few millimetres wide for an occluder 100 mm
// above the target).
constexpr double kWholenessRingMm = 10.0;

}  // namespace

PartialViewInput TargetTracker::partialViewInput(const Frame& frame, const BlobCandidate& chosen,
                                                 const TargetObservation& obs) const {
    PartialViewInput in;
    in.cloud = &frame.cloud;
    in.bandMask = &mask_;
    in.labels = &blobAnalyzer_.labels();
    if (!frame.left.empty()) in.left = &frame.left;
    in.blob = chosen.blob;
    in.bandCentreMm = obs.explanation.bandCentreMm;
    in.bandHalfWidthMm = obs.explanation.bandHalfWidthMm;
    in.zMaxMm = config_.zMaxMm;
    in.axes = obs.pose.linear();
    in.imageAxisRad = obs.yawRad;
    in.sizeMm = sizeMm_;
    in.predictedMm = reference_.positionMm;
    return in;
}

bool TargetTracker::outlineIsWhole(const Frame& frame, const BlobCandidate& chosen,
                                   const TargetObservation& obs) const {
    const double areaMm2 = sizeMm_.x() * sizeMm_.y();
    if (areaMm2 <= 0.0) return false;
    // Pixels per millimetre at the target, from its own visible area and known size: no
    // camera constant.
    const double pxPerMm = std::sqrt(chosen.blob.areaPx / areaMm2);
    const int ringPx = std::clamp(static_cast<int>(std::lround(kWholenessRingMm * pxPerMm)), 2, 80);
    return surroundingsOf(partialViewInput(frame, chosen, obs), config_.partialView, ringPx)
        .whole();
}

void TargetTracker::rememberSpan(const Frame& frame, const BlobCandidate& chosen,
                                 const TargetObservation& obs, bool first) {
    const auto span =
        partialView_.visibleSpanMm(partialViewInput(frame, chosen, obs), config_.partialView);
    if (!span || !span->allFinite() || span->minCoeff() <= 0.0) return;
    sizeMm_ = first || sizeMm_.minCoeff() <= 0.0
                  ? span.value()
                  : Eigen::Vector2d(0.9 * sizeMm_ + 0.1 * span.value());
}

bool TargetTracker::measurePartlyHidden(const Frame& frame, const BlobCandidate& chosen,
                                        TargetObservation& obs) {
    if (sizeMm_.minCoeff() <= 0.0) return false;
    const auto est = partialView_.locate(partialViewInput(frame, chosen, obs), config_.partialView);
    if (!est) {
        obs.reason += "; partly hidden, not located: " + est.error();
        return false;
    }
    if (!est->majorConstrained && !est->minorConstrained) {
        obs.reason += "; partly hidden, no true edge: " + est->summary;
        return false;
    }
    if (!filter_.update(est->centreMm, est->covarianceMm2)) return false;
    if (filter_.lastUpdateGated()) {
        distrustOutlier(obs);
        return true;
    }
    TargetQuality& q = obs.quality;
    q.positionFromEdges = true;
    q.trueEdges =
        static_cast<int>(std::count(est->edges.begin(), est->edges.end(), EdgeKind::True));
    const bool both = est->majorConstrained && est->minorConstrained;
    if (both) {
        obs.pose.translation() = est->centreMm;
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> xy(
            est->covarianceMm2.topLeftCorner<2, 2>());
        q.positionSigmaMm = std::sqrt(std::max(xy.eigenvalues().maxCoeff(), 0.0));
    } else {
        // One axis is fixed by an edge, the other is the filter's: report the fused estimate.
        obs.pose.translation().head<2>() = filter_.position().head<2>();
        obs.pose.translation().z() = est->centreMm.z();
        q.positionSigmaMm = filter_.positionSigmaMm();
    }
    q.trusted[static_cast<int>(PoseAxis::X)] = both;
    q.trusted[static_cast<int>(PoseAxis::Y)] = both;
    if (est->axisFromEdges) {
        // The true edges' directions are the target's, however much of it is hidden: a yaw.
        const double yaw = continuousYaw(est->imageAxisRad);
        lastYawRad_ = obs.yawRad = yaw;
        haveYaw_ = true;
        obs.pose.linear() = orientationFrom(obs.pitchRad, obs.rollRad, yaw);
        q.trusted[static_cast<int>(PoseAxis::Yaw)] = true;
    }
    obs.reason += "; partly hidden, centre from its edges: " + est->summary;
    return true;
}

}  // namespace vgr
