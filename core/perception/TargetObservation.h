#pragma once
// What perception tells control and the GUI about the target in one frame. The contract: every
// number is finite whenever the status says the target was measured (Locked, Ambiguous) or
// predicted (Occluded); `quality.trusted` says which of the six axes a controller may act on.

#include "core/geometry/Pose.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vgr {

enum class TargetStatus {
    Locked,     // measured, and it is the tracked object
    Ambiguous,  // measured, but another candidate fits nearly as well: do not act on it blindly
    Occluded,   // not seen this frame; pose and velocity are the filter's prediction
    Lost,       // not seen for longer than the coast time; the operator must select again
    NoTarget,   // nothing selected, or the input could not be used (see reason)
};
const char* toString(TargetStatus status);

// Index into TargetQuality::trusted, in the order of Vector6d.
enum class PoseAxis { X = 0, Y, Z, Roll, Pitch, Yaw };

// The turns that leave the target's outline unchanged, as its measured outline shows them: its
// yaw is defined only modulo them.
enum class OutlineSymmetry {
    Unknown,      // not measured yet (or not from a whole view)
    HalfTurn,     // elongated (a rectangle): yaw from the major axis, modulo 180 degrees
    QuarterTurn,  // a square: yaw from its sides' directions, modulo 90 degrees
    Round,        // a disc: no yaw at all; the yaw loop holds
};
const char* toString(OutlineSymmetry symmetry);

struct TargetQuality {
    int validPoints = 0;           // valid points of the blob used for the measurement
    double planeResidualMm = 0.0;  // RMS distance of the inliers to the fitted plane
    int planeInliers = 0;
    double visibleAreaRatio = 0.0;    // blob area / the target's expected area at this depth
    double identityConfidence = 0.0;  // 0..1: how sure we are that this is the selected object
    int windowGrowthPx = 0;           // how far the 5x5 position window had to grow
    // A partly hidden target: x, y from the true edges of its visible part and its known size.
    bool positionFromEdges = false;
    int trueEdges = 0;             // of its four edges (major low/high, minor low/high)
    double positionSigmaMm = 0.0;  // 1-sigma of the measured x, y along their worst direction
    // Measured in this frame, per axis (x, y, z, roll, pitch, yaw); an axis that is not holds the
    // filter's prediction (x, y, z) or the last measured value (roll, pitch, yaw).
    std::array<bool, 6> trusted{};
    // The symmetry of the tracked outline, learnt from whole views; the yaw is modulo it.
    OutlineSymmetry outline = OutlineSymmetry::Unknown;
    bool isTrusted(PoseAxis axis) const { return trusted[static_cast<int>(axis)]; }
    // x, y and z all measured in this frame: what "locked" means in the run report.
    bool positionMeasured() const { return trusted[0] && trusted[1] && trusted[2]; }
};

struct CandidateExplanation {
    int id = 0;  // blob label, ordered bottom-left to top-right from 1
    cv::Rect bbox;
    cv::Point2d centroidPx;
    double areaPx = 0.0;
    Eigen::Vector3d positionMm = Eigen::Vector3d::Zero();  // 5x5 window at the centroid
    bool hasPosition = false;
    double areaRatio = 0.0;   // area / expected area of the target at this depth
    double distanceMm = 0.0;  // to the prediction (tracking) ...
    double distancePx = 0.0;  // ... or to the click (selection)
    double gateRadiusMm = 0.0;
    bool passedSize = false;
    bool passedPosition = false;
    bool passedHeight = false;
    double cost = 0.0;             // smaller is better; only meaningful when all gates pass
    double likelihoodShare = 0.0;  // share of the summed likelihoods of gated candidates
    bool chosen = false;
    std::string reason;  // why it won or what excluded it
};

struct TargetExplanation {
    cv::Mat bandPassMask;  // CV_8UC1, 255 inside the band (empty when not kept)
    double bandCentreMm = 0.0;
    double bandHalfWidthMm = 0.0;
    std::vector<CandidateExplanation> candidates;
    std::string decision;  // one sentence: what was chosen and why
};

struct TargetObservation {
    TargetStatus status = TargetStatus::NoTarget;
    std::string reason;  // why this status; always set for anything but Locked
    std::uint64_t frameSequence = 0;
    double timestampS = 0.0;

    // Target frame in the camera frame: origin = measured centroid point (mm), z = outward surface
    // normal (toward the camera), x = the blob's major axis on the surface. An axis that is not
    // trusted holds the filter's estimate (x, y) or the last trusted value (roll, pitch, yaw).
    Pose pose = Pose::Identity();
    cv::Point2d centroidPx;
    // Relative to the camera: yaw = angle of the major axis in the image, from +x toward +y
    // (image y points down); pitch = atan(dz/dx), roll = atan(dz/dy): the surface's slant along
    // the camera's x and y axes, positive when it recedes from the camera toward +x / +y.
    double rollRad = 0.0;
    double pitchRad = 0.0;
    double yawRad = 0.0;
    Eigen::Vector3d velocityMmS = Eigen::Vector3d::Zero();       // camera frame, from the filter
    Eigen::Vector3d accelerationMmS2 = Eigen::Vector3d::Zero();  // camera frame, from the filter
    // Locked: the target's own yaw rate about the camera's optical axis (rad/s, positive as the
    // yaw), fitted over its last clean views; nothing when they do not tell a turn from noise.
    std::optional<double> yawRateRadS;
    double heightMm = 0.0;  // camera z of the target: the band-pass centre for the next frame
    // The target's outline lengths along its major and minor axes (mm), learnt from whole
    // views; zero until it was seen whole.
    Eigen::Vector2d sizeMm = Eigen::Vector2d::Zero();
    double secondsSinceMeasured = 0.0;
    // Occluded: the track is confident enough that control may follow its prediction for a
    // short while (SafetyLimits::predictionFollowMaxS): a steady motion model and a clean view
    // of the whole target shortly before it was hidden.
    bool predictionConfident = false;

    TargetQuality quality;
    TargetExplanation explanation;

    bool measured() const {
        return status == TargetStatus::Locked || status == TargetStatus::Ambiguous;
    }
    bool hasPose() const { return measured() || status == TargetStatus::Occluded; }
};

}  // namespace vgr
