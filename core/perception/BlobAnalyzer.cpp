#include "core/perception/BlobAnalyzer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vgr {

namespace {

// Fills, inside a zero-padded blob mask, the background regions that do not reach the border
// and are at most `maxHolePx` large. Returns the number of pixels filled. The background is
// labelled 4-connected too (by the same fast labeller); a hole that meets the outside only at a
// corner pixel therefore counts as a hole.
int fillSmallHoles(cv::Mat& paddedMask, int maxHolePx, RunLengthLabeller& labeller, cv::Mat& background,
                   cv::Mat& holeLabels, std::vector<ComponentStats>& holeStats) {
    cv::bitwise_not(paddedMask, background);
    const int n = labeller.label(background, holeLabels, holeStats);
    const int outside = holeLabels.at<int>(0, 0);
    int filled = 0;
    for (int l = 1; l < n; ++l) {
        if (l == outside) continue;
        const int area = holeStats[l].area;
        if (area > maxHolePx) continue;
        const cv::Rect r = holeStats[l].bbox;
        for (int y = r.y; y < r.y + r.height; ++y) {
            const int* lab = holeLabels.ptr<int>(y);
            std::uint8_t* m = paddedMask.ptr<std::uint8_t>(y);
            for (int x = r.x; x < r.x + r.width; ++x)
                if (lab[x] == l) m[x] = 255;
        }
        filled += area;
    }
    return filled;
}

void copyBlobPadded(const cv::Mat& labels, const cv::Rect& bbox, int label, cv::Mat& padded) {
    padded.create(bbox.height + 2, bbox.width + 2, CV_8UC1);
    padded.setTo(0);
    for (int y = 0; y < bbox.height; ++y) {
        const int* lab = labels.ptr<int>(bbox.y + y) + bbox.x;
        std::uint8_t* m = padded.ptr<std::uint8_t>(y + 1) + 1;
        for (int x = 0; x < bbox.width; ++x) m[x] = lab[x] == label ? 255 : 0;
    }
}

}  // namespace

Status BlobAnalyzer::analyze(const cv::Mat& mask, const BlobSettings& settings,
                             std::vector<Blob>& blobs) {
    blobs.clear();
    holeFillPx_ = settings.holeFillPx;
    if (mask.empty() || mask.type() != CV_8UC1)
        return Status::failure("blob analysis: the band-pass mask must be a non-empty CV_8UC1 image");
    const int n = labeller_.label(mask, labels_, componentStats_);

    for (int l = 1; l < n; ++l) {
        const int area = componentStats_[l].area;
        if (area < std::max(settings.minAreaPx, 1)) continue;
        Blob b;
        b.label = l;
        b.bbox = componentStats_[l].bbox;
        b.areaPx = area;
        measure(b, settings);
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

void BlobAnalyzer::measure(Blob& b, const BlobSettings& settings) {
    copyBlobPadded(labels_, b.bbox, b.label, blobMask_);
    const bool mayHaveHoles = b.areaPx < static_cast<double>(b.bbox.area());
    if (mayHaveHoles && settings.holeFillPx > 0)
        b.filledHolePx = fillSmallHoles(blobMask_, settings.holeFillPx, holeLabeller_, background_, holeLabels_,
                                        holeStats_);

    const cv::Moments m = cv::moments(blobMask_, true);
    b.areaPx = m.m00;
    // Moments are of the padded mask: its origin is one pixel up-left of the bbox.
    b.centroidPx = cv::Point2d(m.m10 / m.m00 + b.bbox.x - 1, m.m01 / m.m00 + b.bbox.y - 1);
    const double a = m.mu20 / m.m00;
    const double c = m.mu02 / m.m00;
    const double bxy = m.mu11 / m.m00;
    b.majorAxisRad = 0.5 * std::atan2(2.0 * bxy, a - c);
    const double common = std::sqrt(4.0 * bxy * bxy + (a - c) * (a - c));
    const double l1 = 0.5 * (a + c + common);
    const double l2 = std::max(0.5 * (a + c - common), 0.0);
    // Full axis lengths of the ellipse with the same second moments.
    b.majorLengthPx = 4.0 * std::sqrt(l1);
    b.minorLengthPx = 4.0 * std::sqrt(l2);
}

void BlobAnalyzer::filledBlobMask(const Blob& blob, cv::Mat& out) const {
    cv::Mat padded, background, holeLabels;
    RunLengthLabeller labeller;
    std::vector<ComponentStats> holeStats;
    copyBlobPadded(labels_, blob.bbox, blob.label, padded);
    if (blob.filledHolePx > 0) fillSmallHoles(padded, holeFillPx_, labeller, background, holeLabels, holeStats);
    padded(cv::Rect(1, 1, blob.bbox.width, blob.bbox.height)).copyTo(out);
}

}  // namespace vgr
