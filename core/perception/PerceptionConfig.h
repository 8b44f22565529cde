#pragma once
// Settings of the perception step, as a value struct. Units: millimetres, pixels, seconds.
// Defaults suit the paper's cell (plates of about 110 mm seen from 400 to 800 mm, 640x480).

#include "core/common/Status.h"
#include "core/perception/TargetMotionFilter.h"

namespace vgr {

// How pitch and roll are measured. PlaneFit is the default; PaperWindows is the method of the
// paper (two 5x5 windows adjacent to the centroid window along each image axis).
enum class OrientationMethod { PlaneFit, PaperWindows };
const char* toString(OrientationMethod method);

struct PlaneFitSettings {
    int maxPoints = 2500;                // the blob is subsampled evenly down to this many points
    int minPoints = 30;                  // fewer valid points and the fit is not attempted
    int iterations = 3;                  // refits after rejecting outliers
    double minOutlierThresholdMm = 1.5;  // outliers: beyond max(this, 3 robust sigmas)
    double maxTrustedResidualMm = 4.0;   // RMS residual above which pitch/roll are not trusted
};

struct AssociationGates {
    // Radius around the predicted position within which a blob can be the target. It grows with
    // the filter's uncertainty, but never by more than the target's own half diagonal, so an
    // identical neighbour one object away stays outside while the target is hidden.
    double positionMm = 35.0;
    double heightMm = 30.0;             // |z(candidate) - z(predicted)|
    double minVisibleAreaRatio = 0.12;  // smaller than this share of the target: not the target
    // Ambiguous when the best candidate's share of the summed candidate likelihoods is below
    // this (another candidate explains the measurement nearly as well).
    double minIdentityShare = 0.8;
    double maxCoastS = 1.5;  // hidden longer than this: Lost
    // A hidden target's prediction is confident (control may follow it for a short while) when
    // its 1-sigma is within this share of the target's half diagonal and the whole target was
    // seen, clean, at most cleanViewMaxAgeS ago.
    double confidentSigmaRatio = 0.25;
    double cleanViewMaxAgeS = 1.5;
};

struct TrustThresholds {
    double minVisibleForPosition = 0.95;  // x, y: a partly hidden blob's centroid is biased
    // The major axis changes with the visible shape; below this, the yaw comes from the true
    // edges (PartialViewLocator) or is held.
    double minVisibleForYaw = 0.95;
    double minElongationForYaw = 1.08;  // major/minor axis length; below: axis undefined
    // An outline too round for an axis is a square when it fills at least this share of its
    // minimum-area rectangle (SquareOutline: a square 0.95 to 0.99, a disc pi/4 = 0.785); its
    // yaw is then measured modulo 90 degrees. Below it: a disc, no yaw.
    double minRectangleFillForYaw = 0.88;
    double minVisibleForOrientation = 0.35;  // pitch, roll from the plane fit
    double minSpanMm = 15.0;                 // the fitted points must span this much both ways
};

// A partly hidden target's centre from the true edges of its visible part (PartialViewLocator).
struct PartialViewSettings {
    bool enabled = true;
    // How far beyond an edge to look for the occluder, in pixels: its no-depth band is as wide
    // as the disparity difference between occluder and target (about 50 px for a plate 150 mm
    // above a target 600 mm away with a 90 mm baseline and f = 1000 px).
    int occluderSearchPx = 90;
    double edgeBandMm = 2.0;            // pixels this close to the extreme belong to the edge
    double maxOccludedEdgeShare = 0.2;  // more of an edge's pixels border the occluder: not true
    double edgeSigmaMm = 1.0;           // 1-sigma of one true edge's position
    double sizeSigmaMm = 1.0;           // 1-sigma of the known length
    double maxSpanRatio =
        1.12;  // a visible span longer than this x the known length: not the target
    // Beyond an edge, a pixel without depth whose 5x5 neighbourhood in the left image varies by
    // more than this (grey-level standard deviation) is the target continuing unseen by depth.
    // Plain surfaces with sensor noise stay near 1-2; the printed target is far above.
    double minTextureStdGrey = 4.0;
    int textureMarginPx = 4;  // pixels next to the edge see the edge itself: skipped
    int plainRunPx = 6;       // this many plain pixels in a row beyond an edge: background
};

// A target that depth cannot see where it was predicted (the left image's band with no stereo
// partner, a matcher's hole) is found in the left image from its appearance (ImageReacquirer):
// x and y from the image, depth from the track, until depth sees it again.
struct ImageReacquireSettings {
    bool enabled = true;
    double minScore = 0.55;  // normalized cross-correlation of the appearance
    // Only where depth is missing: valid points in the predicted footprint below this share. A
    // nearer occluder has depth, and an identical plate over the target must not be taken.
    double maxDepthShare = 0.2;
};

struct PerceptionConfig {
    double zMaxMm = 2000.0;         // deeper points are false correspondences: NaN
    double bandHalfWidthMm = 30.0;  // band-pass on z: height +- this
    int minBlobAreaPx = 150;        // blobs smaller than this are removed
    int holeFillPx = 2000;          // holes up to this area inside a blob are filled
    int windowSizePx = 5;           // the paper's sampling window (odd)
    int maxWindowGrowthPx = 25;     // a window grows by one pixel each side up to this
    double sizeGateRatio = 0.6;     // the paper's size gate: area within [r, 1/r] x reference
    OrientationMethod orientation = OrientationMethod::PlaneFit;
    PlaneFitSettings planeFit;
    AssociationGates gates;
    TrustThresholds trust;
    PartialViewSettings partialView;
    ImageReacquireSettings imageReacquire;
    TargetMotionFilter::Settings filter;  // the target's motion model (TargetMotionFilter)
    bool keepMaskInExplanation = true;    // copies the band-pass mask into each observation

    // Names the first field out of range.
    Status validate() const;
};

}  // namespace vgr
