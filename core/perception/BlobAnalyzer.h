#pragma once
// The paper's blob analysis on a binary band-pass mask: 4-connected labelling (RunLengthLabeller), removal of blobs
// smaller than n pixels, filling of small holes inside each blob, and per blob its area,
// centroid, bounding box and principal axes from second moments. Blobs are numbered in the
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

    // CV_32S labels of the last analysis (before hole filling; 0 = background).
    const cv::Mat& labels() const { return labels_; }

    // Writes the filled blob (255) into `out`, the size of its bbox.
    void filledBlobMask(const Blob& blob, cv::Mat& out) const;

private:
    void measure(Blob& blob, const BlobSettings& settings);

    int holeFillPx_ = 0;
    RunLengthLabeller labeller_;
    std::vector<ComponentStats> componentStats_;
    cv::Mat labels_;
    cv::Mat blobMask_;   // padded bbox workspace
    RunLengthLabeller holeLabeller_;
    cv::Mat background_;
    cv::Mat holeLabels_;
    std::vector<ComponentStats> holeStats_;
};

}  // namespace vgr
