#pragma once
// 4-connected component labelling of a binary mask through its runs (row segments) and a
// union-find over overlapping runs of adjacent rows. Same partition and statistics as
// cv::connectedComponentsWithStats(mask, ..., 4, CV_32S) (the tests compare them), but several
// times faster on band-pass masks, which are a few large blobs: the work is per run, not per
// pixel, apart from writing the labels. Buffers are reused across calls.

#include "core/perception/RowRuns.h"

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <vector>

namespace vgr {

struct ComponentStats {
    cv::Rect bbox;
    int area = 0;
    cv::Point firstPixel;  // in raster order
    // Raw moments of the component's pixels (sum of x, y, x^2, y^2, x*y), summed per run in
    // closed form, so a blob's centroid and axes need no second pass over its pixels.
    double sumX = 0.0, sumY = 0.0, sumXX = 0.0, sumYY = 0.0, sumXY = 0.0;
};

class RunLengthLabeller {
  public:
    using Run = vgr::Run;

    // Labels `mask` (CV_8UC1, nonzero = foreground) into `labels` (CV_32S, 0 = background,
    // 1..n in raster order of each component's first pixel). stats[0] is the background's
    // placeholder. Returns n + 1, as OpenCV does.
    int label(const cv::Mat& mask, cv::Mat& labels, std::vector<ComponentStats>& stats);
    // The same without writing a label image; runs and their labels stay readable until the
    // next call.
    int labelRuns(const cv::Mat& mask, std::vector<ComponentStats>& stats);
    // Labels runs that are already encoded (a mask's, or runs built directly from a cloud).
    // `runs` must stay alive while runs() and labelOfRun() are used.
    int labelRuns(const RowRuns& runs, std::vector<ComponentStats>& stats);

    const std::vector<Run>& runs() const { return runs_->runs; }
    int labelOfRun(std::size_t run) const { return runLabel_[run]; }
    // Writes each run's label into `labels` (CV_32S of the runs' image size); other pixels are
    // left as they are.
    void paintLabels(cv::Mat& labels) const;

  private:
    int find(int i);
    void unite(int a, int b);

    RowRuns ownRuns_;  // a mask's runs, for the mask entry points
    const RowRuns* runs_ = &ownRuns_;
    std::vector<int> parent_;
    std::vector<int> labelOfRoot_;
    std::vector<int> runLabel_;
    std::vector<cv::Point> maxCorner_;
};

}  // namespace vgr
