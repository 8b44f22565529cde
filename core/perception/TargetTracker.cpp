#include "core/perception/TargetTracker.h"

#include "core/perception/CloudPreprocessor.h"
#include "core/perception/SurfaceSampler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace vgr {

namespace {

// The yaw rate learns only from a (nearly) full view: a partly hidden blob's axis is biased.
constexpr double kMinVisibleForYawRate = 0.99;
// The yaw-rate fit (for control) takes views whose outline nothing hides (outlineIsWhole): the
// area ratio of a whole target varies by a few percent as perspective and tilt change, so the
// ratio gate is loose, and the outline's surroundings tell a cut one (whose axis turns as the
// cut moves) from a whole one.
constexpr double kMinVisibleForYawFit = 0.95;

std::string frameName(const Frame& frame) { return "frame " + std::to_string(frame.sequence); }

std::string secondsText(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f s", s);
    return buf;
}

bool touchesImageBorder(const Blob& blob, const Frame& frame) {
    const cv::Rect& b = blob.bbox;
    return b.x <= 0 || b.y <= 0 || b.x + b.width >= frame.cloud.cols ||
           b.y + b.height >= frame.cloud.rows;
}

}  // namespace

// Target frame from its surface normal (toward the camera) and the image angle of its major axis.
Eigen::Matrix3d TargetTracker::orientationFrom(double pitchRad, double rollRad, double yawRad) {
    const double sx = std::tan(pitchRad), sy = std::tan(rollRad);
    const Eigen::Vector3d z = Eigen::Vector3d(sx, sy, -1.0).normalized();
    // The major axis on the surface: along (cos, sin) in the image, rising with the slant.
    const double c = std::cos(yawRad), s = std::sin(yawRad);
    Eigen::Vector3d x(c, s, sx * c + sy * s);
    x = (x - x.dot(z) * z).normalized();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix3d r;
    r.col(0) = x;
    r.col(1) = y;
    r.col(2) = z;
    return r;
}

TargetTracker::TargetTracker(const PerceptionConfig& config) {
    if (!configure(config)) configure(PerceptionConfig{});
}

Status TargetTracker::configure(const PerceptionConfig& config) {
    if (Status s = config.validate(); !s) return s;
    config_ = config;
    filter_.configure(config.filter);
    return Status::success();
}

void TargetTracker::reset() {
    state_ = TrackState::Idle;
    reference_ = TrackPrediction{};
    filter_ = TargetMotionFilter{};
    filter_.configure(config_.filter);
    lastPose_ = Pose::Identity();
    lastRollRad_ = lastPitchRad_ = lastYawRad_ = 0.0;
    haveYaw_ = false;
    outline_ = OutlineSymmetry::Unknown;
    yawRateRadS_ = 0.0;
    yawFit_.reset();
    stepTimeS_ = stepDtS_ = 0.0;
    sizeMm_.setZero();
    fullViewsSinceSpan_ = 0;
    referenceCutByBorder_ = false;
    lastMeasuredS_ = 0.0;
    lastCleanViewS_ = -1e9;
    imageReacquirer_.forget();
}

TargetObservation TargetTracker::baseObservation(const Frame& frame) const {
    TargetObservation obs;
    obs.frameSequence = frame.sequence;
    obs.timestampS = std::isfinite(frame.timestampS) ? frame.timestampS : 0.0;
    obs.explanation.bandHalfWidthMm = config_.bandHalfWidthMm;
    return obs;
}

void TargetTracker::findCandidates(const Frame& frame, double bandCentreMm, double bandHalfWidthMm,
                                   TargetObservation& obs) {
    bandPassMask(frame.cloud, config_.zMaxMm, bandCentreMm, bandHalfWidthMm, mask_);
    obs.explanation.bandCentreMm = bandCentreMm;
    obs.explanation.bandHalfWidthMm = bandHalfWidthMm;
    if (config_.keepMaskInExplanation) obs.explanation.bandPassMask = mask_.clone();
    blobAnalyzer_.analyze(mask_, BlobSettings{config_.minBlobAreaPx, config_.holeFillPx}, blobs_);
    candidates_.clear();
    const SampleFilter inBand{config_.zMaxMm, &mask_};
    for (const Blob& b : blobs_) {
        BlobCandidate c;
        c.blob = b;
        const cv::Point2i px(static_cast<int>(std::lround(b.centroidPx.x)),
                             static_cast<int>(std::lround(b.centroidPx.y)));
        const auto w = growingWindowAverage(frame.cloud, px, config_.windowSizePx,
                                            config_.maxWindowGrowthPx, inBand);
        c.hasPosition = w.ok();
        if (w) c.positionMm = w->meanMm;
        candidates_.push_back(c);
    }
}

bool TargetTracker::measureChosen(const Frame& frame, const BlobCandidate& chosen, double areaRatio,
                                  TargetObservation& obs) {
    const auto m =
        measurer_.onBlob(frame.cloud, mask_, blobAnalyzer_.labels(), chosen.blob, config_);
    if (!m) {
        obs.reason = m.error();
        return false;
    }
    const auto& t = config_.trust;
    const Blob& b = chosen.blob;
    TargetQuality& q = obs.quality;
    q.validPoints = static_cast<int>(b.areaPx) - b.filledHolePx;
    q.planeResidualMm = m->planeValid ? m->planeResidualMm : 0.0;
    q.planeInliers = m->planeInliers;
    q.visibleAreaRatio = areaRatio;
    q.windowGrowthPx = m->windowGrowthPx;

    const bool positionTrusted = areaRatio >= t.minVisibleForPosition && m->windowGrowthPx >= 0;
    const OutlineYaw outline = measureOutlineYaw(b, areaRatio);
    const bool yawTrusted = outline.trusted;
    bool slantTrusted = m->slantValid && areaRatio >= t.minVisibleForOrientation;
    if (m->planeValid)
        slantTrusted = slantTrusted &&
                       m->planeResidualMm <= config_.planeFit.maxTrustedResidualMm &&
                       m->minorSpanMm >= t.minSpanMm;
    else
        slantTrusted = false;

    double yaw = outline.yawRad;
    if (yawTrusted) {
        if (haveYaw_ && state_ == TrackState::Tracking && stepDtS_ > 1e-3 &&
            areaRatio >= kMinVisibleForYawRate) {
            // lastYawRad_ is this frame's prediction: the innovation corrects the rate, so that
            // a turning target's yaw keeps turning through a hide. Only from a full view: the
            // yaw of a partly hidden blob (0.85..0.95 visible) is biased and feeds a false rate.
            constexpr double kRateGain = 0.3, kMaxRateRadS = 2.0 * std::numbers::pi;
            yawRateRadS_ =
                std::clamp(yawRateRadS_ + kRateGain * wrapAngle(yaw - lastYawRad_) / stepDtS_,
                           -kMaxRateRadS, kMaxRateRadS);
        }
        lastYawRad_ = yaw;
        haveYaw_ = true;
    }
    double pitch = lastPitchRad_, roll = lastRollRad_;
    if (slantTrusted || (state_ != TrackState::Tracking && m->slantValid)) {
        pitch = m->pitchRad;
        roll = m->rollRad;
    }
    if (slantTrusted) {
        lastPitchRad_ = pitch;
        lastRollRad_ = roll;
    }
    q.trusted = {positionTrusted, positionTrusted, true, slantTrusted, slantTrusted, yawTrusted};
    q.outline = outline_;

    obs.pose.linear() = orientationFrom(pitch, roll, yaw);
    obs.pose.translation() = m->positionMm;
    obs.pitchRad = pitch;
    obs.rollRad = roll;
    obs.yawRad = yaw;
    obs.centroidPx = b.centroidPx;
    obs.heightMm = m->positionMm.z();
    lastMeasurement_ = m.value();
    return true;
}

void TargetTracker::rememberSize(const SurfaceMeasurement& m, bool first) {
    if (!m.planeValid) return;
    const double halfDiagonal = 0.5 * std::hypot(m.majorSpanMm, m.minorSpanMm);
    // The target's own depth range: its half diagonal times the surface's slope, plus noise.
    const double slope = m.normal.head<2>().norm() / std::max(std::abs(m.normal.z()), 0.1);
    const double zHalf = halfDiagonal * slope + 3.0 * m.planeResidualMm;
    const double a = first ? 1.0 : 0.1;
    reference_.halfDiagonalMm = (1.0 - a) * reference_.halfDiagonalMm + a * halfDiagonal;
    reference_.zHalfExtentMm = (1.0 - a) * reference_.zHalfExtentMm + a * zHalf;
}

void TargetTracker::fillPredicted(TargetObservation& obs, double timeS) const {
    obs.pose = lastPose_;
    obs.pose.translation() = filter_.position();
    obs.velocityMmS = filter_.velocity();
    obs.accelerationMmS2 = filter_.acceleration();
    obs.rollRad = lastRollRad_;
    obs.pitchRad = lastPitchRad_;
    obs.yawRad = lastYawRad_;
    obs.centroidPx = lastCentroidPx_;
    obs.heightMm = filter_.position().z();
    obs.secondsSinceMeasured = std::max(timeS - lastMeasuredS_, 0.0);
    obs.quality.trusted = {};
    obs.quality.outline = outline_;
}

void TargetTracker::distrustOutlier(TargetObservation& obs) const {
    // The filter took the measurement only as far as its gate: the blob is not where the target
    // can be (merged with a neighbour, or a cut taken for an edge). Control then follows the
    // filter's x, y, not the blob's, and the reason says so.
    const double offMm = (obs.pose.translation().head<2>() - filter_.position().head<2>()).norm();
    obs.pose.translation().head<2>() = filter_.position().head<2>();
    obs.quality.trusted[static_cast<int>(PoseAxis::X)] = false;
    obs.quality.trusted[static_cast<int>(PoseAxis::Y)] = false;
    obs.quality.positionSigmaMm = filter_.positionSigmaMm();
    char text[96];
    std::snprintf(text, sizeof text, "; its centre %.0f mm from the track: not taken", offMm);
    obs.reason += text;
}

TargetObservation TargetTracker::finish(TargetObservation obs) const {
    obs.sizeMm = sizeMm_;
    // A disc has no yaw to align with: its yaw is never trusted, and the reason says why.
    if (obs.measured() && obs.quality.outline == OutlineSymmetry::Round)
        obs.reason += "; a round outline: no yaw";
    const bool finite = isFinite(obs.pose) && obs.velocityMmS.allFinite() &&
                        obs.accelerationMmS2.allFinite() && std::isfinite(obs.rollRad) &&
                        std::isfinite(obs.pitchRad) && std::isfinite(obs.yawRad) &&
                        std::isfinite(obs.centroidPx.x) && std::isfinite(obs.centroidPx.y);
    if (!finite) {
        // The contract is never a NaN pose: say so instead.
        obs.status = TargetStatus::NoTarget;
        obs.reason = "frame " + std::to_string(obs.frameSequence) +
                     ": the measurement was not finite and was discarded";
        obs.pose = Pose::Identity();
        obs.velocityMmS.setZero();
        obs.accelerationMmS2.setZero();
        obs.rollRad = obs.pitchRad = obs.yawRad = 0.0;
        obs.centroidPx = {};
        obs.quality.trusted = {};
    }
    return obs;
}

TargetObservation TargetTracker::select(const Frame& frame, cv::Point2i click) {
    reset();
    TargetObservation obs = baseObservation(frame);
    if (Status s = checkCloud(frame.cloud, frame.left, frameName(frame)); !s) {
        obs.reason = s.message();
        return obs;
    }
    if (click.x < 0 || click.y < 0 || click.x >= frame.cloud.cols || click.y >= frame.cloud.rows) {
        obs.reason = frameName(frame) + ": the click (" + std::to_string(click.x) + ", " +
                     std::to_string(click.y) + ") is outside the " +
                     std::to_string(frame.cloud.cols) + "x" + std::to_string(frame.cloud.rows) +
                     " image";
        return obs;
    }
    const auto height =
        growingWindowAverage(frame.cloud, click, config_.windowSizePx, config_.maxWindowGrowthPx,
                             SampleFilter{config_.zMaxMm, nullptr});
    if (!height) {
        obs.reason = frameName(frame) + ": " + height.error() + " (the click)";
        return obs;
    }
    findCandidates(frame, height->meanMm.z(), config_.bandHalfWidthMm, obs);
    const AssociationResult a =
        associateByClick(candidates_, click, blobAnalyzer_.labels(), obs.explanation.candidates);
    obs.explanation.decision = a.decision;
    if (a.chosen < 0) {
        obs.reason = frameName(frame) + ": " + a.decision;
        return obs;
    }
    if (!measureChosen(frame, candidates_[a.chosen], 1.0, obs)) {
        obs = baseObservation(frame);
        obs.reason = frameName(frame) + ": the chosen blob could not be measured: " + obs.reason;
        return obs;
    }
    obs.quality.identityConfidence = a.identityConfidence;
    if (a.ambiguous) {
        obs.status = TargetStatus::Ambiguous;
        obs.reason = a.decision;
        return finish(obs);
    }
    const BlobCandidate& c = candidates_[a.chosen];
    rememberSize(lastMeasurement_, true);
    rememberSpan(frame, c, obs, true);
    stepTimeS_ = obs.timestampS;
    reference_.referenceAreaPx = c.blob.areaPx;
    referenceCutByBorder_ = touchesImageBorder(c.blob, frame);
    reference_.referenceDepthMm = obs.pose.translation().z();
    filter_.initialize(obs.pose.translation(), obs.timestampS);
    lastPose_ = obs.pose;
    lastCentroidPx_ = obs.centroidPx;
    lastMeasuredS_ = obs.timestampS;
    if (std::all_of(obs.quality.trusted.begin(), obs.quality.trusted.end(),
                    [](bool t) { return t; }))
        rememberAppearance(frame, obs);
    state_ = TrackState::Tracking;
    obs.status = TargetStatus::Locked;
    obs.reason = a.decision;
    return finish(obs);
}

TargetObservation TargetTracker::update(const Frame& frame) { return step(frame, nullptr); }

TargetObservation TargetTracker::update(const Frame& frame,
                                        const Pose& cameraMotionSinceLastFrame) {
    return step(frame, &cameraMotionSinceLastFrame);
}

TargetObservation TargetTracker::step(const Frame& frame, const Pose* cameraMotion) {
    TargetObservation obs = baseObservation(frame);
    if (state_ == TrackState::Idle) {
        obs.reason = "no target selected";
        return obs;
    }
    if (state_ == TrackState::Lost) {
        obs.status = TargetStatus::Lost;
        fillPredicted(obs, obs.timestampS);
        obs.reason = "the target was lost; select it again";
        return finish(obs);
    }
    if (Status s = checkCloud(frame.cloud, frame.left, frameName(frame)); !s) {
        obs.reason = s.message();  // the track is kept: one bad frame does not lose the target
        return obs;
    }
    if (cameraMotion != nullptr && isFinite(*cameraMotion)) {
        filter_.applyCameraMotion(*cameraMotion);
        lastPose_ = cameraMotion->inverse() * lastPose_;
    }
    advanceYaw(obs.timestampS, cameraMotion);
    reference_.positionMm = filter_.predict(obs.timestampS);
    reference_.sigmaMm = filter_.positionSigmaMm();
    reference_.lastCentroidPx = lastCentroidPx_;

    findCandidates(frame, reference_.positionMm.z(), config_.bandHalfWidthMm, obs);
    AssociationResult a = associateByPrediction(candidates_, reference_, config_,
                                                blobAnalyzer_.labels(), obs.explanation.candidates);
    if (a.merged) {
        // Grown into a neighbour inside the band: a band as narrow as the target's own depth
        // range often separates them (a plate on a support next to one on the table).
        const double narrow =
            std::clamp(reference_.zHalfExtentMm + 2.0, 2.0, config_.bandHalfWidthMm);
        if (narrow < config_.bandHalfWidthMm) {
            const std::string first = a.decision;
            findCandidates(frame, reference_.positionMm.z(), narrow, obs);
            a = associateByPrediction(candidates_, reference_, config_, blobAnalyzer_.labels(),
                                      obs.explanation.candidates);
            char buf[96];
            std::snprintf(buf, sizeof buf, "; band narrowed to +-%.1f mm: ", narrow);
            a.decision = first + buf + a.decision;
        }
    }
    obs.explanation.decision = a.decision;
    const double sinceMeasured = obs.timestampS - lastMeasuredS_;

    // What a measurement remembers (held angles) is kept only when it is the target's.
    const double heldRoll = lastRollRad_, heldPitch = lastPitchRad_, heldYaw = lastYawRad_;
    const bool heldHaveYaw = haveYaw_;
    const OutlineSymmetry heldOutline = outline_;
    const double heldYawRate = yawRateRadS_;
    if (a.chosen >= 0 && measureChosen(frame, candidates_[a.chosen], a.areaRatio, obs)) {
        obs.quality.identityConfidence = a.identityConfidence;
        obs.reason = a.decision;
        if (a.ambiguous) {
            lastRollRad_ = heldRoll;
            lastPitchRad_ = heldPitch;
            lastYawRad_ = heldYaw;
            haveYaw_ = heldHaveYaw;
            outline_ = heldOutline;
            yawRateRadS_ = heldYawRate;
            // A best guess, not fed to the filter: a wrong one would carry the track away.
            filter_.forgetAcceleration();
            obs.status = sinceMeasured > config_.gates.maxCoastS ? TargetStatus::Lost
                                                                 : TargetStatus::Ambiguous;
            obs.velocityMmS = filter_.velocity();
            obs.accelerationMmS2 = filter_.acceleration();
            obs.secondsSinceMeasured = sinceMeasured;
            if (obs.status == TargetStatus::Lost) {
                state_ = TrackState::Lost;
                obs.reason =
                    "identity uncertain for " + secondsText(sinceMeasured) + ": " + a.decision;
                fillPredicted(obs, obs.timestampS);
            }
            return finish(obs);
        }
        // A partly hidden target's centroid moves toward its visible part: its x and y would drag
        // the filter (and its velocity) along, so the filter coasts in x, y and the observation
        // reports the filter's x, y, flagged untrusted. Its height is unbiased.
        // Just above the trust threshold the bias is small but it grows every frame, which a
        // filter would read as velocity: the measurement noise grows with the hidden share.
        // Below the trust threshold the centre comes from the blob's true edges instead
        // (measurePartlyHidden); only when that fails does the filter coast in x, y.
        const bool xyMeasured = obs.quality.isTrusted(PoseAxis::X);
        const bool fromEdges = !xyMeasured && config_.partialView.enabled &&
                               measurePartlyHidden(frame, candidates_[a.chosen], obs);
        // Edges not found (the left image's band with no stereo partner cuts the target, and
        // that border is no true edge): its centre from its appearance in the left image.
        const bool fromImage = !xyMeasured && !fromEdges && measureXyInImage(frame, obs);
        if (!fromEdges && !fromImage) {
            const double sigma = config_.filter.measurementNoiseMm;
            const double hiddenShare = std::clamp(1.0 - a.areaRatio, 0.0, 1.0);
            const double sigmaXy =
                xyMeasured ? sigma + 2.0 * reference_.halfDiagonalMm * hiddenShare : 1e5;
            if (!xyMeasured) filter_.forgetAcceleration();
            // A view nearly whole (the area ratio's own noise is a percent or two) is clean.
            const bool clean = xyMeasured && a.areaRatio >= kMinVisibleForYawRate;
            filter_.update(
                obs.pose.translation(), Eigen::Vector3d(sigmaXy, sigmaXy, sigma),
                clean ? TargetMotionFilter::View::Clean : TargetMotionFilter::View::Partial);
            if (xyMeasured && filter_.lastUpdateGated()) distrustOutlier(obs);
            if (!xyMeasured) obs.pose.translation().head<2>() = filter_.position().head<2>();
            obs.quality.positionSigmaMm = xyMeasured ? sigmaXy : filter_.positionSigmaMm();
        }
        obs.velocityMmS = filter_.velocity();
        obs.accelerationMmS2 = filter_.acceleration();
        obs.status = TargetStatus::Locked;
        if (obs.quality.isTrusted(PoseAxis::Yaw) && a.areaRatio >= kMinVisibleForYawFit &&
            outlineIsWhole(frame, candidates_[a.chosen], obs))
            yawFit_.add(obs.timestampS, obs.yawRad);
        obs.yawRateRadS = yawFit_.rateRadS(obs.timestampS);
        const double maxRatio = 1.0 / config_.sizeGateRatio;
        if (a.areaRatio >= 0.9 && a.areaRatio <= maxRatio && !filter_.lastUpdateGated()) {
            // Follow slow changes of the visible size (tilt, a new reference after a partial view).
            const double z = obs.pose.translation().z();
            const double areaAtReference = candidates_[a.chosen].blob.areaPx *
                                           (z / reference_.referenceDepthMm) *
                                           (z / reference_.referenceDepthMm);
            // A target selected while the image border cut it has a reference too small: it is
            // taken whole from each larger view until the border no longer cuts it.
            const bool growingFromBorder = referenceCutByBorder_ && a.areaRatio > 1.0;
            const double blend = growingFromBorder ? 1.0 : 0.1;
            reference_.referenceAreaPx =
                (1.0 - blend) * reference_.referenceAreaPx + blend * areaAtReference;
            rememberSize(lastMeasurement_, growingFromBorder);
            if (growingFromBorder) rememberSpan(frame, candidates_[a.chosen], obs, true);
            if (!touchesImageBorder(candidates_[a.chosen].blob, frame))
                referenceCutByBorder_ = false;
            // The known size changes slowly (tilt) and its measurement costs more than the rest
            // of the step: it is refreshed every kSpanRefreshFrames full views.
            constexpr int kSpanRefreshFrames = 10;
            if (a.areaRatio >= 0.98 && obs.quality.isTrusted(PoseAxis::Yaw) &&
                ++fullViewsSinceSpan_ >= kSpanRefreshFrames) {
                rememberSpan(frame, candidates_[a.chosen], obs, false);
                fullViewsSinceSpan_ = 0;
            }
        }
        if (a.areaRatio >= 0.9 && std::all_of(obs.quality.trusted.begin(),
                                              obs.quality.trusted.end(), [](bool t) { return t; }))
            lastCleanViewS_ = obs.timestampS;
        lastPose_ = obs.pose;
        lastCentroidPx_ = obs.centroidPx;
        lastMeasuredS_ = obs.timestampS;
        return finish(obs);
    }

    obs.quality = TargetQuality{};
    if (sinceMeasured <= config_.gates.maxCoastS && reacquireInImage(frame, obs)) {
        lastMeasuredS_ = obs.timestampS;
        return finish(obs);
    }
    filter_.forgetAcceleration();
    if (sinceMeasured <= config_.gates.maxCoastS) {
        obs.status = TargetStatus::Occluded;
        fillPredicted(obs, obs.timestampS);
        // A steady motion model: the filter coasts along the steady turn it saw, or its own
        // uncertainty is still small against the target's size.
        const bool steady = filter_.coastingOnArc() ||
                            filter_.positionSigmaMm() <=
                                config_.gates.confidentSigmaRatio * reference_.halfDiagonalMm;
        obs.predictionConfident =
            steady && obs.timestampS - lastCleanViewS_ <= config_.gates.cleanViewMaxAgeS;
        obs.reason = "not seen for " + secondsText(sinceMeasured) + " (" + a.decision +
                     "); reporting the prediction";
    } else {
        obs.status = TargetStatus::Lost;
        state_ = TrackState::Lost;
        fillPredicted(obs, obs.timestampS);
        obs.reason = "not seen for " + secondsText(sinceMeasured) + ", longer than " +
                     secondsText(config_.gates.maxCoastS) + " (" + a.decision + ")";
    }
    return finish(obs);
}

Result<SurfaceMeasurement> TargetTracker::measureAtPixel(const Frame& frame, cv::Point2i pixel,
                                                         int patchHalfPx) {
    if (Status s = checkCloud(frame.cloud, frame.left, frameName(frame)); !s)
        return Result<SurfaceMeasurement>::failure(s.message());
    auto m = measurer_.atPixel(frame.cloud, pixel, config_, std::max(patchHalfPx, 2));
    if (!m) return Result<SurfaceMeasurement>::failure(frameName(frame) + ": " + m.error());
    return m;
}

}  // namespace vgr
