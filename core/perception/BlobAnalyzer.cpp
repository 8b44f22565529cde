#include "core/perception/BlobAnalyzer.h"

#include <algorithm>
#include <cmath>

namespace vgr {

void BlobAnalyzer::fillHoles(const RowRuns& runs, int maxHolePx) {
    const int rows = runs.size.height, cols = runs.size.width;
    filledRuns_.reset(runs.size);
    holePxOfFilledRun_.clear();
    if (maxHolePx <= 0) {
        filledRuns_.runs = runs.runs;
        filledRuns_.rowFirst = runs.rowFirst;
        holePxOfFilledRun_.assign(runs.runs.size(), 0);
        holeStats_.clear();
        return;
    }
    // A hole: a 4-connected background region that does not reach the image border. (A region
    // that meets the outside only at a corner pixel counts as a hole.)
    background_.reset(runs.size);
    for (int r = 0; r < rows; ++r) {
        background_.beginRow(r);
        int c = 0;
        for (int k = runs.rowFirst[r]; k < runs.rowFirst[r + 1]; ++k) {
            if (runs.runs[k].begin > c) background_.runs.push_back({r, c, runs.runs[k].begin});
            c = runs.runs[k].end;
        }
        if (c < cols) background_.runs.push_back({r, c, cols});
        background_.endRow(r);
    }
    const int n = holeLabeller_.labelRuns(background_, holeStats_);
    holeFilled_.assign(static_cast<std::size_t>(n), 0);
    for (int l = 1; l < n; ++l) {
        ComponentStats& h = holeStats_[l];
        const cv::Rect b = h.bbox;
        const bool touchesBorder =
            b.x == 0 || b.y == 0 || b.x + b.width == cols || b.y + b.height == rows;
        if (touchesBorder || h.area > maxHolePx) h.area = 0;  // not filled
        holeFilled_[l] = h.area > 0 ? 1 : 0;
    }

    // A filled hole joins the runs on either side of each of its gaps: the filled mask's runs.
    for (int r = 0; r < rows; ++r) {
        filledRuns_.beginRow(r);
        const int k0 = runs.rowFirst[r], k1 = runs.rowFirst[r + 1];
        if (k0 < k1) {
            int gap = background_.rowFirst[r] + (runs.runs[k0].begin > 0 ? 1 : 0);
            Run current = runs.runs[k0];
            int holePx = 0;
            for (int k = k0 + 1; k < k1; ++k) {
                const Run& next = runs.runs[k];
                bool join = next.begin == current.end;  // touching runs: no gap between them
                if (!join) {
                    join =
                        holeFilled_[holeLabeller_.labelOfRun(static_cast<std::size_t>(gap))] != 0;
                    if (join) holePx += next.begin - current.end;
                    ++gap;
                }
                if (join) {
                    current.end = next.end;
                } else {
                    filledRuns_.runs.push_back(current);
                    holePxOfFilledRun_.push_back(holePx);
                    current = next;
                    holePx = 0;
                }
            }
            filledRuns_.runs.push_back(current);
            holePxOfFilledRun_.push_back(holePx);
        }
        filledRuns_.endRow(r);
    }
}

void BlobAnalyzer::paintLabels() {
    if (labels_.size() != filledRuns_.size || labels_.type() != CV_32S) {
        labels_.create(filledRuns_.size, CV_32S);
        labels_.setTo(0);
    } else {
        for (const Run& run : paintedRuns_)
            std::fill_n(labels_.ptr<int>(run.row) + run.begin, run.end - run.begin, 0);
    }
    labeller_.paintLabels(labels_);
    paintedRuns_.assign(filledRuns_.runs.begin(), filledRuns_.runs.end());
}

Status BlobAnalyzer::analyze(const cv::Mat& mask, const BlobSettings& settings,
                             std::vector<Blob>& blobs) {
    if (mask.empty() || mask.type() != CV_8UC1) {
        blobs.clear();
        return Status::failure(
            "blob analysis: the band-pass mask must be a non-empty CV_8UC1 image");
    }
    maskRuns_.encode(mask);
    return analyze(maskRuns_, settings, blobs);
}

Status BlobAnalyzer::analyze(const RowRuns& runs, const BlobSettings& settings,
                             std::vector<Blob>& blobs) {
    blobs.clear();
    if (runs.size.width <= 0 || runs.size.height <= 0 ||
        runs.rowFirst.size() != static_cast<std::size_t>(runs.size.height) + 1)
        return Status::failure("blob analysis: the band-pass runs must describe a non-empty image");
    fillHoles(runs, settings.holeFillPx);
    const int n = labeller_.labelRuns(filledRuns_, componentStats_);
    paintLabels();

    // Which blob each filled hole went to: the label of the run that took it in.
    filledPerLabel_.assign(static_cast<std::size_t>(n), 0);
    for (std::size_t i = 0; i < holePxOfFilledRun_.size(); ++i)
        filledPerLabel_[labeller_.labelOfRun(i)] += holePxOfFilledRun_[i];

    for (int l = 1; l < n; ++l) {
        const ComponentStats& cs = componentStats_[l];
        // Removal of small objects counts the pixels measured, not the filled ones.
        if (cs.area - filledPerLabel_[l] < std::max(settings.minAreaPx, 1)) continue;
        Blob b;
        b.label = l;
        b.bbox = cs.bbox;
        b.areaPx = cs.area;
        b.filledHolePx = filledPerLabel_[l];
        const double m00 = cs.area;
        const double cx = cs.sumX / m00, cy = cs.sumY / m00;
        b.centroidPx = cv::Point2d(cx, cy);
        // Central second moments per pixel; pixels are unit squares, hence the 1/12.
        const double a = cs.sumXX / m00 - cx * cx + 1.0 / 12.0;
        const double c = cs.sumYY / m00 - cy * cy + 1.0 / 12.0;
        const double bxy = cs.sumXY / m00 - cx * cy;
        b.majorAxisRad = 0.5 * std::atan2(2.0 * bxy, a - c);
        const double common = std::sqrt(4.0 * bxy * bxy + (a - c) * (a - c));
        const double l1 = 0.5 * (a + c + common);
        const double l2 = std::max(0.5 * (a + c - common), 0.0);
        // Full axis lengths of the ellipse with the same second moments.
        b.majorLengthPx = 4.0 * std::sqrt(l1);
        b.minorLengthPx = 4.0 * std::sqrt(l2);
        blobs.push_back(b);
    }
    orderBottomLeftToTopRight(blobs);
    return Status::success();
}

void BlobAnalyzer::orderBottomLeftToTopRight(std::vector<Blob>& blobs) {
    // Order of a scan from the bottom row up, left to right: the key of a blob is the leftmost
    // pixel of its lowest row.
    orderKeys_.clear();
    for (std::size_t i = 0; i < blobs.size(); ++i) {
        const Blob& b = blobs[i];
        const int row = b.bbox.y + b.bbox.height - 1;
        const int* lab = labels_.ptr<int>(row);
        int left = b.bbox.x;
        while (left < b.bbox.x + b.bbox.width - 1 && lab[left] != b.label) ++left;
        orderKeys_.push_back({{row, left}, i});
    }
    std::sort(orderKeys_.begin(), orderKeys_.end(), [](const auto& a, const auto& b) {
        if (a.first.first != b.first.first) return a.first.first > b.first.first;
        return a.first.second < b.first.second;
    });
    ordered_.clear();
    for (std::size_t k = 0; k < orderKeys_.size(); ++k) {
        ordered_.push_back(blobs[orderKeys_[k].second]);
        ordered_.back().id = static_cast<int>(k) + 1;
    }
    blobs.swap(ordered_);
}

void BlobAnalyzer::filledBlobMask(const Blob& blob, cv::Mat& out) const {
    out = labels_(blob.bbox) == blob.label;
}

}  // namespace vgr
