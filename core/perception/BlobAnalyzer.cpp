#include "core/perception/BlobAnalyzer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vgr {

void BlobAnalyzer::fillHoles(const cv::Mat& mask, int maxHolePx) {
    mask.copyTo(filled_);
    holeStats_.clear();
    if (maxHolePx <= 0) return;
    // A hole: a 4-connected background region that does not reach the image border. (A region
    // that meets the outside only at a corner pixel counts as a hole.)
    cv::bitwise_not(mask, background_);
    const int n = holeLabeller_.labelRuns(background_, holeStats_);
    const cv::Rect image(0, 0, mask.cols, mask.rows);
    for (int l = 1; l < n; ++l) {
        ComponentStats& h = holeStats_[l];
        const cv::Rect r = h.bbox;
        const bool touchesBorder = r.x == 0 || r.y == 0 || r.x + r.width == image.width || r.y + r.height == image.height;
        if (touchesBorder || h.area > maxHolePx) h.area = 0;  // not filled
    }
    const auto& runs = holeLabeller_.runs();
    for (std::size_t i = 0; i < runs.size(); ++i)
        if (holeStats_[holeLabeller_.labelOfRun(i)].area > 0)
            std::fill_n(filled_.ptr<std::uint8_t>(runs[i].row) + runs[i].begin, runs[i].end - runs[i].begin,
                        std::uint8_t{255});
}

Status BlobAnalyzer::analyze(const cv::Mat& mask, const BlobSettings& settings,
                             std::vector<Blob>& blobs) {
    blobs.clear();
    if (mask.empty() || mask.type() != CV_8UC1)
        return Status::failure("blob analysis: the band-pass mask must be a non-empty CV_8UC1 image");
    fillHoles(mask, settings.holeFillPx);
    const int n = labeller_.label(filled_, labels_, componentStats_);

    // Which blob each filled hole went to: the label now at its first pixel.
    filledPerLabel_.assign(static_cast<std::size_t>(n), 0);
    for (std::size_t h = 1; h < holeStats_.size(); ++h)
        if (holeStats_[h].area > 0)
            filledPerLabel_[labels_.at<int>(holeStats_[h].firstPixel)] += holeStats_[h].area;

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

    // Order of a scan from the bottom row up, left to right: the key of a blob is the leftmost
    // pixel of its lowest row.
    struct Key {
        int bottom;
        int left;
    };
    std::vector<std::pair<Key, std::size_t>> keys;
    keys.reserve(blobs.size());
    for (std::size_t i = 0; i < blobs.size(); ++i) {
        const Blob& b = blobs[i];
        const int row = b.bbox.y + b.bbox.height - 1;
        const int* lab = labels_.ptr<int>(row);
        int left = b.bbox.x;
        while (left < b.bbox.x + b.bbox.width - 1 && lab[left] != b.label) ++left;
        keys.push_back({{row, left}, i});
    }
    std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
        if (a.first.bottom != b.first.bottom) return a.first.bottom > b.first.bottom;
        return a.first.left < b.first.left;
    });
    std::vector<Blob> ordered;
    ordered.reserve(blobs.size());
    for (std::size_t k = 0; k < keys.size(); ++k) {
        ordered.push_back(blobs[keys[k].second]);
        ordered.back().id = static_cast<int>(k) + 1;
    }
    blobs.swap(ordered);
    return Status::success();
}

void BlobAnalyzer::filledBlobMask(const Blob& blob, cv::Mat& out) const {
    out = labels_(blob.bbox) == blob.label;
}

}  // namespace vgr
