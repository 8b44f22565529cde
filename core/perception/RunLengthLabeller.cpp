#include "core/perception/RunLengthLabeller.h"

#include <algorithm>
#include <cstring>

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
    if (a < b) parent_[b] = a;
    else parent_[a] = b;
}

int RunLengthLabeller::label(const cv::Mat& mask, cv::Mat& labels, std::vector<ComponentStats>& stats) {
    return run(mask, &labels, stats);
}

int RunLengthLabeller::labelRuns(const cv::Mat& mask, std::vector<ComponentStats>& stats) {
    return run(mask, nullptr, stats);
}

int RunLengthLabeller::run(const cv::Mat& mask, cv::Mat* labels, std::vector<ComponentStats>& stats) {
    CV_Assert(mask.type() == CV_8UC1);
    runs_.clear();
    rowFirstRun_.assign(static_cast<std::size_t>(mask.rows) + 1, 0);
    for (int r = 0; r < mask.rows; ++r) {
        rowFirstRun_[r] = static_cast<int>(runs_.size());
        const std::uint8_t* m = mask.ptr<std::uint8_t>(r);
        int c = 0;
        while (c < mask.cols) {
            while (c < mask.cols && m[c] == 0) ++c;
            if (c == mask.cols) break;
            const int begin = c;
            while (c < mask.cols && m[c] != 0) ++c;
            runs_.push_back({r, begin, c});
        }
    }
    rowFirstRun_[mask.rows] = static_cast<int>(runs_.size());

    parent_.resize(runs_.size());
    for (std::size_t i = 0; i < runs_.size(); ++i) parent_[i] = static_cast<int>(i);
    for (int r = 1; r < mask.rows; ++r) {
        int a = rowFirstRun_[r - 1];
        const int aEnd = rowFirstRun_[r];
        int b = rowFirstRun_[r];
        const int bEnd = rowFirstRun_[r + 1];
        // Two runs of adjacent rows touch (4-connected) when they share a column.
        while (a < aEnd && b < bEnd) {
            if (runs_[a].begin < runs_[b].end && runs_[b].begin < runs_[a].end) unite(a, b);
            if (runs_[a].end < runs_[b].end) ++a;
            else ++b;
        }
    }

    // Components numbered by their root run, i.e. in raster order of their first pixel.
    labelOfRoot_.assign(runs_.size(), 0);
    stats.assign(1, ComponentStats{});
    for (std::size_t i = 0; i < runs_.size(); ++i) {
        const int root = find(static_cast<int>(i));
        if (root == static_cast<int>(i)) {
            labelOfRoot_[i] = static_cast<int>(stats.size());
            ComponentStats c;
            c.bbox = cv::Rect(runs_[i].begin, runs_[i].row, 0, 0);
            c.firstPixel = cv::Point(runs_[i].begin, runs_[i].row);
            stats.push_back(c);
        }
    }
    maxCorner_.assign(stats.size(), cv::Point(-1, -1));
    std::vector<cv::Point>& maxCorner = maxCorner_;
    if (labels != nullptr) {
        labels->create(mask.size(), CV_32S);
        labels->setTo(0);
    }
    runLabel_.resize(runs_.size());
    for (std::size_t i = 0; i < runs_.size(); ++i) {
        const Run& run = runs_[i];
        const int l = labelOfRoot_[find(static_cast<int>(i))];
        runLabel_[i] = l;
        ComponentStats& s = stats[l];
        const double n = run.end - run.begin;
        const double first = run.begin, last = run.end - 1.0, y = run.row;
        const double sx = 0.5 * (first + last) * n;
        // Sum of x^2 over [first, last] = S(last) - S(first - 1), S(k) = k(k+1)(2k+1)/6.
        const double sxx = (last * (last + 1.0) * (2.0 * last + 1.0) - (first - 1.0) * first * (2.0 * first - 1.0)) / 6.0;
        s.sumX += sx;
        s.sumY += y * n;
        s.sumXX += sxx;
        s.sumYY += y * y * n;
        s.sumXY += y * sx;
        s.area += run.end - run.begin;
        s.bbox.x = std::min(s.bbox.x, run.begin);
        maxCorner[l].x = std::max(maxCorner[l].x, run.end - 1);
        maxCorner[l].y = std::max(maxCorner[l].y, run.row);
        if (labels != nullptr) std::fill_n(labels->ptr<int>(run.row) + run.begin, run.end - run.begin, l);
    }
    for (std::size_t l = 1; l < stats.size(); ++l) {
        stats[l].bbox.width = maxCorner[l].x - stats[l].bbox.x + 1;
        stats[l].bbox.height = maxCorner[l].y - stats[l].bbox.y + 1;
    }
    return static_cast<int>(stats.size());
}

}  // namespace vgr
