#include "core/perception/RunLengthLabeller.h"

#include <algorithm>

namespace vgr {

int RunLengthLabeller::find(int i) {
    while (parent_[i] != i) {
        parent_[i] = parent_[parent_[i]];  // path halving
        i = parent_[i];
    }
    return i;
}

void RunLengthLabeller::unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    // The smaller index stays root, so a component's root is its first run in raster order.
    if (a < b)
        parent_[b] = a;
    else
        parent_[a] = b;
}

int RunLengthLabeller::label(const cv::Mat& mask, cv::Mat& labels,
                             std::vector<ComponentStats>& stats) {
    const int n = labelRuns(mask, stats);
    labels.create(mask.size(), CV_32S);
    labels.setTo(0);
    paintLabels(labels);
    return n;
}

int RunLengthLabeller::labelRuns(const cv::Mat& mask, std::vector<ComponentStats>& stats) {
    CV_Assert(mask.type() == CV_8UC1);
    ownRuns_.encode(mask);
    return labelRuns(ownRuns_, stats);
}

void RunLengthLabeller::paintLabels(cv::Mat& labels) const {
    CV_Assert(labels.type() == CV_32S && labels.size() == runs_->size);
    const std::vector<Run>& runs = runs_->runs;
    for (std::size_t i = 0; i < runs.size(); ++i)
        std::fill_n(labels.ptr<int>(runs[i].row) + runs[i].begin, runs[i].end - runs[i].begin,
                    runLabel_[i]);
}

int RunLengthLabeller::labelRuns(const RowRuns& rowRuns, std::vector<ComponentStats>& stats) {
    runs_ = &rowRuns;
    const std::vector<Run>& runs = rowRuns.runs;
    const std::vector<int>& rowFirstRun = rowRuns.rowFirst;
    const int rows = rowRuns.size.height;

    parent_.resize(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i) parent_[i] = static_cast<int>(i);
    for (int r = 1; r < rows; ++r) {
        int a = rowFirstRun[r - 1];
        const int aEnd = rowFirstRun[r];
        int b = rowFirstRun[r];
        const int bEnd = rowFirstRun[r + 1];
        // Two runs of adjacent rows touch (4-connected) when they share a column.
        while (a < aEnd && b < bEnd) {
            if (runs[a].begin < runs[b].end && runs[b].begin < runs[a].end) unite(a, b);
            if (runs[a].end < runs[b].end)
                ++a;
            else
                ++b;
        }
    }

    // Components numbered by their root run, i.e. in raster order of their first pixel.
    labelOfRoot_.assign(runs.size(), 0);
    stats.assign(1, ComponentStats{});
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const int root = find(static_cast<int>(i));
        if (root == static_cast<int>(i)) {
            labelOfRoot_[i] = static_cast<int>(stats.size());
            ComponentStats c;
            c.bbox = cv::Rect(runs[i].begin, runs[i].row, 0, 0);
            c.firstPixel = cv::Point(runs[i].begin, runs[i].row);
            stats.push_back(c);
        }
    }
    maxCorner_.assign(stats.size(), cv::Point(-1, -1));
    std::vector<cv::Point>& maxCorner = maxCorner_;
    runLabel_.resize(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const Run& run = runs[i];
        const int l = labelOfRoot_[find(static_cast<int>(i))];
        runLabel_[i] = l;
        ComponentStats& s = stats[l];
        const double n = run.end - run.begin;
        const double first = run.begin, last = run.end - 1.0, y = run.row;
        const double sx = 0.5 * (first + last) * n;
        // Sum of x^2 over [first, last] = S(last) - S(first - 1), S(k) = k(k+1)(2k+1)/6.
        const double sxx = (last * (last + 1.0) * (2.0 * last + 1.0) -
                            (first - 1.0) * first * (2.0 * first - 1.0)) /
                           6.0;
        s.sumX += sx;
        s.sumY += y * n;
        s.sumXX += sxx;
        s.sumYY += y * y * n;
        s.sumXY += y * sx;
        s.area += run.end - run.begin;
        s.bbox.x = std::min(s.bbox.x, run.begin);
        maxCorner[l].x = std::max(maxCorner[l].x, run.end - 1);
        maxCorner[l].y = std::max(maxCorner[l].y, run.row);
    }
    for (std::size_t l = 1; l < stats.size(); ++l) {
        stats[l].bbox.width = maxCorner[l].x - stats[l].bbox.x + 1;
        stats[l].bbox.height = maxCorner[l].y - stats[l].bbox.y + 1;
    }
    return static_cast<int>(stats.size());
}

}  // namespace vgr
