#include "tests/bench/PeerSegmentation.h"

#include "core/perception/CloudPreprocessor.h"
#include "core/perception/SurfaceSampler.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>

namespace vgr::bench {

int findFillableHoles(const cv::Mat& mask, int maxHolePx, cv::Mat& holeLabels,
                      std::vector<FillableHole>& holes) {
    holes.clear();
    cv::Mat background, stats, centroids;
    cv::bitwise_not(mask, background);
    const int n =
        cv::connectedComponentsWithStats(background, holeLabels, stats, centroids, 4, CV_32S);
    for (int l = 1; l < n; ++l) {
        const cv::Rect b(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
                         stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT));
        const int area = stats.at<int>(l, cv::CC_STAT_AREA);
        if (b.x == 0 || b.y == 0 || b.br().x == mask.cols || b.br().y == mask.rows ||
            area > maxHolePx)
            continue;
        FillableHole h;
        h.label = l;
        h.bbox = b;
        h.areaPx = area;
        h.sumPx = cv::Point2d(centroids.at<double>(l, 0), centroids.at<double>(l, 1)) * area;
        // The hole's first pixel in its top row has foreground to its left: the hole does not
        // reach the border, and a background neighbour would belong to the same hole.
        const int* row = holeLabels.ptr<int>(b.y);
        int x = b.x;
        while (row[x] != l) ++x;
        h.ownerPx = cv::Point(x - 1, b.y);
        holes.push_back(h);
    }
    return n;
}

void paintHoles(const cv::Mat& holeLabels, const std::vector<int>& value, cv::Mat& out) {
    for (int r = 0; r < holeLabels.rows; ++r) {
        const int* h = holeLabels.ptr<int>(r);
        for (int c = 0; c < holeLabels.cols; ++c) {
            const int v = value[static_cast<std::size_t>(h[c])];
            if (v == 0) continue;
            if (out.type() == CV_8U)
                out.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(v);
            else
                out.at<int>(r, c) = v;
        }
    }
}

int PeerAssociation::select(const std::vector<PeerCandidate>& candidates, int labelAtClick,
                            cv::Point2i click, double timeS) {
    int chosen = -1;
    double best = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const PeerCandidate& c = candidates[i];
        if (!c.hasPosition) continue;
        const double d =
            c.label == labelAtClick ? -1.0 : cv::norm(c.centroidPx - cv::Point2d(click));
        if (d < best) {
            best = d;
            chosen = static_cast<int>(i);
        }
    }
    if (chosen < 0) return -1;
    const PeerCandidate& c = candidates[static_cast<std::size_t>(chosen)];
    positionMm_ = c.positionMm;
    velocityMmS_.setZero();
    timeS_ = timeS;
    referenceAreaPx_ = c.areaPx;
    referenceDepthMm_ = c.positionMm.z();
    return chosen;
}

double PeerAssociation::predictedHeightMm(double timeS) const {
    return positionMm_.z() + velocityMmS_.z() * (timeS - timeS_);
}

int PeerAssociation::update(const std::vector<PeerCandidate>& candidates, double timeS) {
    const double dt = timeS - timeS_;
    const Eigen::Vector3d predicted = positionMm_ + velocityMmS_ * dt;
    int chosen = -1;
    double best = config_.gates.positionMm;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const PeerCandidate& c = candidates[i];
        if (!c.hasPosition) continue;
        const double depth = referenceDepthMm_ / c.positionMm.z();
        const double ratio = c.areaPx / (referenceAreaPx_ * depth * depth);
        if (ratio < config_.sizeGateRatio || ratio > 1.0 / config_.sizeGateRatio) continue;
        const double d = (c.positionMm - predicted).norm();
        if (d <= best) {
            best = d;
            chosen = static_cast<int>(i);
        }
    }
    if (chosen < 0 || dt <= 0.0) return chosen;
    const Eigen::Vector3d p = candidates[static_cast<std::size_t>(chosen)].positionMm;
    velocityMmS_ = 0.5 * velocityMmS_ + 0.5 * (p - positionMm_) / dt;
    positionMm_ = p;
    timeS_ = timeS;
    return chosen;
}

std::optional<Eigen::Vector3d> SegmentationPeer::select(std::size_t frameIndex, const Frame& frame,
                                                        cv::Point2i click) {
    const auto height =
        growingWindowAverage(frame.cloud, click, config_.windowSizePx, config_.maxWindowGrowthPx,
                             SampleFilter{config_.zMaxMm, nullptr});
    if (!height) return std::nullopt;
    const cv::Mat* labels = nullptr;
    segment(frameIndex, frame, height->meanMm.z(), candidates_, labels);
    const int chosen = track_.select(candidates_, labels->at<int>(click), click, frame.timestampS);
    if (chosen < 0) return std::nullopt;
    return candidates_[static_cast<std::size_t>(chosen)].positionMm;
}

std::optional<Eigen::Vector3d> SegmentationPeer::update(std::size_t frameIndex,
                                                        const Frame& frame) {
    const cv::Mat* labels = nullptr;
    segment(frameIndex, frame, track_.predictedHeightMm(frame.timestampS), candidates_, labels);
    const int chosen = track_.update(candidates_, frame.timestampS);
    if (chosen < 0) return std::nullopt;
    return candidates_[static_cast<std::size_t>(chosen)].positionMm;
}

void SegmentationPeer::positionCandidates(const Frame& frame, const cv::Mat& bandMask,
                                          std::vector<PeerCandidate>& candidates) const {
    const SampleFilter inBand{config_.zMaxMm, &bandMask};
    for (PeerCandidate& c : candidates) {
        const cv::Point2i px(static_cast<int>(std::lround(c.centroidPx.x)),
                             static_cast<int>(std::lround(c.centroidPx.y)));
        const auto w = growingWindowAverage(frame.cloud, px, config_.windowSizePx,
                                            config_.maxWindowGrowthPx, inBand);
        c.hasPosition = w.ok();
        if (w) c.positionMm = w->meanMm;
    }
}

void BlobAnalyzerPeer::segment(std::size_t, const Frame& frame, double bandCentreMm,
                               std::vector<PeerCandidate>& candidates, const cv::Mat*& labels) {
    bandPassMask(frame.cloud, config_.zMaxMm, bandCentreMm, config_.bandHalfWidthMm, band_);
    analyzer_.analyze(band_, BlobSettings{config_.minBlobAreaPx, config_.holeFillPx}, blobs_);
    candidates.clear();
    for (const Blob& b : blobs_) {
        PeerCandidate c;
        c.label = b.label;
        c.areaPx = b.areaPx;
        c.centroidPx = b.centroidPx;
        candidates.push_back(c);
    }
    positionCandidates(frame, band_, candidates);
    labels = &analyzer_.labels();
}

void OpenCvPeer::segment(std::size_t, const Frame& frame, double bandCentreMm,
                         std::vector<PeerCandidate>& candidates, const cv::Mat*& labels) {
    bandPassMask(frame.cloud, config_.zMaxMm, bandCentreMm, config_.bandHalfWidthMm, band_);
    const int holeLabels = findFillableHoles(band_, config_.holeFillPx, holeLabels_, holes_);
    band_.copyTo(filled_);
    fillValue_.assign(static_cast<std::size_t>(holeLabels), 0);
    for (const FillableHole& h : holes_) fillValue_[static_cast<std::size_t>(h.label)] = 255;
    paintHoles(holeLabels_, fillValue_, filled_);
    const int n = cv::connectedComponentsWithStats(filled_, labels_, stats_, centroids_, 4, CV_32S);
    // The minimum size counts measured pixels, not filled ones, as ours does.
    filledOfLabel_.assign(static_cast<std::size_t>(n), 0);
    for (const FillableHole& h : holes_)
        filledOfLabel_[static_cast<std::size_t>(labels_.at<int>(h.ownerPx))] += h.areaPx;
    candidates.clear();
    for (int l = 1; l < n; ++l) {
        const int area = stats_.at<int>(l, cv::CC_STAT_AREA);
        if (area - filledOfLabel_[static_cast<std::size_t>(l)] < config_.minBlobAreaPx) continue;
        PeerCandidate c;
        c.label = l;
        c.areaPx = area;
        c.centroidPx = cv::Point2d(centroids_.at<double>(l, 0), centroids_.at<double>(l, 1));
        candidates.push_back(c);
    }
    positionCandidates(frame, band_, candidates);
    labels = &labels_;
}

}  // namespace vgr::bench
