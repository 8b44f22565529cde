#pragma once
// Which blob is the target. At selection: the blob under the click, else the one whose centroid
// is nearest to it (the paper). While tracking: the paper's size gate and nearest-to-last-
// location rule, made robust to identical neighbours and occlusion by gating on the filter's
// predicted position and the target's height, scoring the survivors and saying when two of them
// fit nearly equally well instead of guessing.

#include "core/perception/BlobAnalyzer.h"
#include "core/perception/PerceptionConfig.h"
#include "core/perception/TargetObservation.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <string>
#include <vector>

namespace vgr {

struct BlobCandidate {
    Blob blob;
    bool hasPosition = false;
    Eigen::Vector3d positionMm = Eigen::Vector3d::Zero();  // window at the centroid
};

struct TrackPrediction {
    Eigen::Vector3d positionMm = Eigen::Vector3d::Zero();
    double sigmaMm = 0.0;          // 1-sigma position uncertainty of the prediction
    double referenceAreaPx = 0.0;  // the target's full area at referenceDepthMm
    double referenceDepthMm = 0.0;
    double halfDiagonalMm = 50.0;  // the target's size on its surface
    double zHalfExtentMm = 0.0;    // half the target's own depth range (tilt), plus noise
    cv::Point2d lastCentroidPx;    // where it was last seen
};

struct AssociationResult {
    int chosen = -1;         // index into the candidates, or -1
    bool ambiguous = false;  // a best guess exists (chosen) but is not safe to act on
    bool merged = false;     // the chosen blob is the target grown into a same-height neighbour
    double identityShare = 0.0;
    double identityConfidence = 0.0;
    double areaRatio = 0.0;  // of the chosen one
    std::string decision;
};

// Area a blob of the target would have at `depthMm`: area scales with 1/z^2.
double expectedAreaPx(const TrackPrediction& prediction, double depthMm);

AssociationResult associateByClick(const std::vector<BlobCandidate>& candidates, cv::Point2i click,
                                   const cv::Mat& labels,
                                   std::vector<CandidateExplanation>& explained);

AssociationResult associateByPrediction(const std::vector<BlobCandidate>& candidates,
                                        const TrackPrediction& prediction,
                                        const PerceptionConfig& config, const cv::Mat& labels,
                                        std::vector<CandidateExplanation>& explained);

}  // namespace vgr
