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
    int id = 0;     // 1, 2, ... bottom-left to top-right
    int label = 0;  // value of this blob in BlobAnalyzer::labels()
    cv::Rect bbox;
    double areaPx = 0.0;         // after hole filling
    int filledHolePx = 0;        // pixels added by hole filling
    cv::Point2d centroidPx;      // of the filled blob
    double majorAxisRad = 0.0;   // orientation of the major axis, from +x toward +y, (-pi/2, pi/2]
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
    // The same from the mask's runs (RowRuns::encode of it, or runs built directly from the
    // cloud); the runs must be maximal (no two touching in a row). Fails on an empty image.
    Status analyze(const RowRuns& runs, const BlobSettings& settings, std::vector<Blob>& blobs);

    // CV_32S labels of the last analysis (0 = background). Filled holes carry their blob's
    // label; the band-pass mask tells them apart.
    const cv::Mat& labels() const { return labels_; }

    // Writes the filled blob (255) into `out`, the size of its bbox.
    void filledBlobMask(const Blob& blob, cv::Mat& out) const;

  private:
    // filledRuns_ = runs with the holes of at most maxHolePx filled, and the hole pixels each
    // filled run took in, from the runs alone: the background's runs are the gaps between them.
    void fillHoles(const RowRuns& runs, int maxHolePx);
    // labels_ from the filled runs. Only the pixels labelled last time are cleared, not the
    // whole image: the labels stay valid everywhere at a fraction of the writes.
    void paintLabels();
    void orderBottomLeftToTopRight(std::vector<Blob>& blobs);

    RunLengthLabeller labeller_;
    RunLengthLabeller holeLabeller_;
    RowRuns maskRuns_;    // runs of a mask given to analyze(mask)
    RowRuns background_;  // the gaps between the runs, and the row ends
    RowRuns filledRuns_;  // the runs with small holes filled
    std::vector<int> holePxOfFilledRun_;
    std::vector<char> holeFilled_;  // per background component
    std::vector<Run> paintedRuns_;  // what labels_ holds, to clear it next time
    std::vector<ComponentStats> componentStats_;
    std::vector<ComponentStats> holeStats_;
    std::vector<int> filledPerLabel_;
    std::vector<std::pair<std::pair<int, int>, std::size_t>> orderKeys_;
    std::vector<Blob> ordered_;
    cv::Mat labels_;
};

}  // namespace vgr
