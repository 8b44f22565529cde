#pragma once
// The foreground of a binary image as row runs (maximal horizontal segments), in raster order.
// Blob labelling, hole filling and label painting all work on runs, so that the per-frame work
// is per run, not per pixel. Buffers keep their capacity across frames.

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <cstdint>
#include <vector>

namespace vgr {

struct Run {
    int row;
    int begin;  // first column
    int end;    // one past the last column
};

struct RowRuns {
    cv::Size size;
    std::vector<Run> runs;
    // rows + 1 entries: the runs of row r are runs[rowFirst[r]] .. runs[rowFirst[r + 1] - 1].
    std::vector<int> rowFirst;

    // Empties the runs of an image of `imageSize`; capacity is kept.
    void reset(cv::Size imageSize);
    // The runs of the nonzero pixels of `mask` (CV_8UC1).
    void encode(const cv::Mat& mask);
    // Appends the maximal runs of one mask row (nonzero = foreground) as row `row`. Rows are
    // appended in order, 0 first.
    void appendRow(int row, const std::uint8_t* maskRow);
    // For a writer that pushes the runs of a row itself, between these two calls.
    void beginRow(int row) {
        rowFirst[static_cast<std::size_t>(row)] = static_cast<int>(runs.size());
    }
    void endRow(int row) {
        rowFirst[static_cast<std::size_t>(row) + 1] = static_cast<int>(runs.size());
    }
    int pixelCount() const;
};

}  // namespace vgr
