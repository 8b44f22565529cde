#pragma once
// The paper's blob analysis on a binary band-pass mask, in the paper's order: small holes are
// filled (background regions enclosed by foreground, up to a size), then 4-connected blobs are
// labelled (RunLengthLabeller), blobs smaller than n pixels removed, and per blob its area,
// centroid, bounding box and principal axes come from second moments. Blobs are numbered in the
// order a scan from the bottom-left to the top-right meets them (row by row from the bottom,
// left to right), as in the paper.

#include "core/common/Status.h"
#include "core/perception/RunLengthLabeller.h"

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <vector>

namespace vgr {

struct Blob {
    int id = 0;      // 1, 2, ... bottom-left to top-right
    int label = 0;   // value of this blob in BlobAnalyzer::labels()
    cv::Rect bbox;
    double areaPx = 0.0;       // after hole filling
    int filledHolePx = 0;      // pixels added by hole filling
    cv::Point2d centroidPx;    // of the filled blob
    double majorAxisRad = 0.0; // orientation of the major axis, from +x toward +y, (-pi/2, pi/2]
    double majorLengthPx = 0.0;  // full length of the equivalent ellipse's axes
    double minorLengthPx = 0.0;
    double elongation() const { return minorLengthPx > 0.0 ? majorLengthPx / minorLengthPx : 0.0; }
};

struct BlobSettings {
    int minAreaPx = 150;
    int holeFillPx = 2000;
};

class BlobAnalyzer {
public:
    // Labels `mask` (CV_8UC1, nonzero = in band) and fills `blobs`. Buffers are reused across
    // calls. Fails only on a mask of the wrong type.
    Status analyze(const cv::Mat& mask, const BlobSettings& settings, std::vector<Blob>& blobs);

    // CV_32S labels of the last analysis (0 = background). Filled holes carry their blob's
    // label; the band-pass mask tells them apart.
    const cv::Mat& labels() const { return labels_; }

    // Writes the filled blob (255) into `out`, the size of its bbox.
    void filledBlobMask(const Blob& blob, cv::Mat& out) const;

private:
    void fillHoles(const cv::Mat& mask, int maxHolePx);

    RunLengthLabeller labeller_;
    RunLengthLabeller holeLabeller_;
    std::vector<ComponentStats> componentStats_;
    std::vector<ComponentStats> holeStats_;
    std::vector<int> filledPerLabel_;
    cv::Mat labels_;
    cv::Mat filled_;      // the mask with its small holes filled
    cv::Mat background_;
};

}  // namespace vgr
