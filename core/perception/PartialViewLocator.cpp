#include "core/perception/PartialViewLocator.h"

#include "core/perception/CloudPreprocessor.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace vgr {

const char* toString(EdgeKind kind) {
    switch (kind) {
    case EdgeKind::True: return "true";
    case EdgeKind::Occluded: return "occluded";
    case EdgeKind::ImageBorder: return "at the image border";
    }
    return "unknown";
}

namespace {

constexpr double kUnconstrainedVarianceMm2 = 1e10;
constexpr int kMinPoints = 30;
constexpr int kMaxEdgeSamples = 64;

}  // namespace

Status PartialViewLocator::collect(const PartialViewInput& in) {
    if (in.cloud == nullptr || in.bandMask == nullptr || in.labels == nullptr || in.cloud->type() != CV_32FC3 ||
        in.bandMask->type() != CV_8UC1 || in.labels->type() != CV_32S || in.bandMask->size() != in.cloud->size() ||
        in.labels->size() != in.cloud->size())
        return Status::failure("partial view: cloud, band mask and labels must be CV_32FC3, CV_8UC1 and CV_32S "
                               "of one size");
    const cv::Rect roi = in.blob.bbox & cv::Rect(0, 0, in.cloud->cols, in.cloud->rows);
    points_.clear();
    pixels_.clear();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int v = roi.y; v < roi.y + roi.height; ++v) {
        const auto* label = in.labels->ptr<int>(v);
        const auto* band = in.bandMask->ptr<std::uint8_t>(v);
        const auto* p = in.cloud->ptr<cv::Vec3f>(v);
        for (int u = roi.x; u < roi.x + roi.width; ++u) {
            if (label[u] != in.blob.label || band[u] == 0 || !pointIsValid(p[u], in.zMaxMm)) continue;
            const Eigen::Vector3d q(p[u][0], p[u][1], p[u][2]);
            points_.push_back(q);
            pixels_.emplace_back(u, v);
            sum += q;
        }
    }
    if (static_cast<int>(points_.size()) < kMinPoints)
        return Status::failure("partial view: blob " + std::to_string(in.blob.id) + " has " +
                               std::to_string(points_.size()) + " valid points in the band, fewer than " +
                               std::to_string(kMinPoints));
    originMm_ = sum / static_cast<double>(points_.size());
    axis_[0] = in.axes.col(0).normalized();
    axis_[1] = in.axes.col(1).normalized();
    refineAxes();
    for (int k = 0; k < 2; ++k) {
        s_[k].resize(points_.size());
        for (std::size_t i = 0; i < points_.size(); ++i) s_[k][i] = (points_[i] - originMm_).dot(axis_[k]);
    }
    return Status::success();
}

void PartialViewLocator::refineAxes() {
    // The held or predicted yaw is a few degrees off after a turn, and a few degrees tilt the
    // spans by several millimetres. The target's own orientation is where its visible part's
    // oriented bounding box is smallest: true edges are straight and meet at right angles, and
    // an occluder's cut only removes area. Searched within +-kSearchDeg of the given axes.
    constexpr int kSearchDeg = 15;
    const Eigen::Vector3d u = axis_[0], v = axis_[1];
    double bestArea = std::numeric_limits<double>::infinity();
    int bestDeg = 0;
    for (int deg = -kSearchDeg; deg <= kSearchDeg; ++deg) {
        const double a = deg * std::numbers::pi / 180.0;
        const Eigen::Vector3d au = std::cos(a) * u + std::sin(a) * v, av = -std::sin(a) * u + std::cos(a) * v;
        double lo0 = 1e18, hi0 = -1e18, lo1 = 1e18, hi1 = -1e18;
        for (std::size_t i = 0; i < points_.size(); i += 2) {
            const Eigen::Vector3d d = points_[i] - originMm_;
            const double p0 = d.dot(au), p1 = d.dot(av);
            lo0 = std::min(lo0, p0);
            hi0 = std::max(hi0, p0);
            lo1 = std::min(lo1, p1);
            hi1 = std::max(hi1, p1);
        }
        const double area = (hi0 - lo0) * (hi1 - lo1);
        if (area < bestArea) {
            bestArea = area;
            bestDeg = deg;
        }
    }
    axisCorrectionRad_ = bestDeg * std::numbers::pi / 180.0;
    axis_[0] = std::cos(axisCorrectionRad_) * u + std::sin(axisCorrectionRad_) * v;
    axis_[1] = -std::sin(axisCorrectionRad_) * u + std::cos(axisCorrectionRad_) * v;
}

PartialViewLocator::Extremes PartialViewLocator::extremes() {
    // The k-th extreme rather than the extreme: a stray point must not move an edge.
    Extremes e;
    e.originMm = originMm_;
    const std::size_t n = points_.size();
    const std::size_t k = std::clamp<std::size_t>(n / 1000, 2, 8);
    for (int a = 0; a < 2; ++a) {
        scratch_ = s_[a];
        std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(k), scratch_.end());
        e.lo[a] = scratch_[k];
        std::nth_element(scratch_.begin(), scratch_.end() - 1 - static_cast<std::ptrdiff_t>(k), scratch_.end());
        e.hi[a] = scratch_[n - 1 - k];
    }
    return e;
}

double PartialViewLocator::occludedShareOf(const PartialViewInput& in, const PartialViewSettings& settings,
                                           int axis, bool low, double extremeMm, double& borderShare) {
    // The axis's direction in the image at the blob (perspective: d(x/z), d(y/z)).
    const Eigen::Vector3d& a = axis_[axis];
    Eigen::Vector2d dir(a.x() - originMm_.x() / originMm_.z() * a.z(), a.y() - originMm_.y() / originMm_.z() * a.z());
    if (dir.norm() < 1e-9) {
        borderShare = 1.0;
        return 1.0;
    }
    dir.normalize();
    if (low) dir = -dir;
    const double nearLimit = in.bandCentreMm - in.bandHalfWidthMm;

    int onEdge = 0;
    for (double s : s_[axis])
        if (low ? s <= extremeMm + settings.edgeBandMm : s >= extremeMm - settings.edgeBandMm) ++onEdge;
    const int stride = std::max(1, onEdge / kMaxEdgeSamples);
    int sampled = 0, occluded = 0, border = 0, seen = 0;
    for (std::size_t i = 0; i < s_[axis].size(); ++i) {
        const double s = s_[axis][i];
        if (!(low ? s <= extremeMm + settings.edgeBandMm : s >= extremeMm - settings.edgeBandMm)) continue;
        if (seen++ % stride != 0) continue;
        ++sampled;
        const cv::Point2i start = pixels_[i];
        for (int step = 1; step <= settings.occluderSearchPx; ++step) {
            const int u = static_cast<int>(std::lround(start.x + dir.x() * step));
            const int v = static_cast<int>(std::lround(start.y + dir.y() * step));
            if (u < 0 || v < 0 || u >= in.cloud->cols || v >= in.cloud->rows) {
                ++border;
                break;
            }
            if (in.labels->at<int>(v, u) == in.blob.label) continue;  // still on the target
            const cv::Vec3f& p = in.cloud->at<cv::Vec3f>(v, u);
            if (!pointIsValid(p, in.zMaxMm)) continue;  // no depth: table, or the occluder's band
            // Nearer: the occluder covers this side. At the target's height or farther: the
            // edge borders something else, not an occluder.
            if (p[2] < nearLimit) ++occluded;
            break;
        }
    }
    if (sampled == 0) {
        borderShare = 1.0;
        return 1.0;
    }
    borderShare = static_cast<double>(border) / sampled;
    return static_cast<double>(occluded) / sampled;
}

Result<Eigen::Vector2d> PartialViewLocator::visibleSpanMm(const PartialViewInput& input) {
    if (Status s = collect(input); !s) return Result<Eigen::Vector2d>::failure(s.message());
    const Extremes e = extremes();
    return Eigen::Vector2d(e.hi[0] - e.lo[0], e.hi[1] - e.lo[1]);
}

Result<PartialViewEstimate> PartialViewLocator::locate(const PartialViewInput& in,
                                                       const PartialViewSettings& settings) {
    using R = Result<PartialViewEstimate>;
    if (!(in.sizeMm.allFinite() && in.sizeMm.minCoeff() > 0.0))
        return R::failure("partial view: the target's known size is not set");
    if (!in.axes.allFinite() || !in.predictedMm.allFinite())
        return R::failure("partial view: the orientation or the prediction is not finite");
    if (Status s = collect(in); !s) return R::failure(s.message());
    const Extremes e = extremes();

    PartialViewEstimate out;
    out.axisCorrectionRad = axisCorrectionRad_;
    const char* axisName[2] = {"major", "minor"};
    double centre[2], variance[2];
    const double oneEdgeVariance =
        settings.edgeSigmaMm * settings.edgeSigmaMm + 0.25 * settings.sizeSigmaMm * settings.sizeSigmaMm;
    for (int k = 0; k < 2; ++k) {
        const double length = in.sizeMm[k];
        const double span = e.hi[k] - e.lo[k];
        out.visibleSpanMm[k] = span;
        const double predicted = (in.predictedMm - originMm_).dot(axis_[k]);
        bool isTrue[2];
        for (int side = 0; side < 2; ++side) {
            double borderShare = 0.0;
            const double share = occludedShareOf(in, settings, k, side == 0, side == 0 ? e.lo[k] : e.hi[k],
                                                 borderShare);
            out.occludedShare[2 * k + side] = share;
            EdgeKind kind = EdgeKind::True;
            if (borderShare > settings.maxOccludedEdgeShare) kind = EdgeKind::ImageBorder;
            else if (share > settings.maxOccludedEdgeShare) kind = EdgeKind::Occluded;
            out.edges[2 * k + side] = kind;
            isTrue[side] = kind == EdgeKind::True;
        }
        const double fromLow = e.lo[k] + 0.5 * length, fromHigh = e.hi[k] - 0.5 * length;
        std::string how;
        centre[k] = predicted;
        variance[k] = kUnconstrainedVarianceMm2;
        if (span > length * settings.maxSpanRatio) {
            how = "visible span longer than the target: not used";
        } else if (isTrue[0] && isTrue[1] && span >= length / settings.maxSpanRatio) {
            centre[k] = 0.5 * (e.lo[k] + e.hi[k]);
            variance[k] = 0.5 * settings.edgeSigmaMm * settings.edgeSigmaMm;
            how = "midpoint of both edges";
        } else if (isTrue[0] && isTrue[1]) {
            // Both look true but the span is short: one is an occluder's edge seen as background.
            // Of the two, the one that agrees with the prediction.
            const bool low = std::abs(fromLow - predicted) <= std::abs(fromHigh - predicted);
            centre[k] = low ? fromLow : fromHigh;
            variance[k] = oneEdgeVariance + 0.25 * (length - span) * (length - span);
            how = low ? "short span, low edge nearer the prediction" : "short span, high edge nearer the prediction";
        } else if (isTrue[0]) {
            centre[k] = fromLow;
            variance[k] = oneEdgeVariance;
            how = "low edge + half the length";
        } else if (isTrue[1]) {
            centre[k] = fromHigh;
            variance[k] = oneEdgeVariance;
            how = "high edge - half the length";
        } else {
            how = "no true edge: the prediction";
        }
        (k == 0 ? out.majorConstrained : out.minorConstrained) = variance[k] < kUnconstrainedVarianceMm2;
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s%s: edges %s/%s, span %.1f of %.1f mm, %s", k == 0 ? "" : "; ",
                      axisName[k], toString(out.edges[2 * k]), toString(out.edges[2 * k + 1]), span, length,
                      how.c_str());
        out.summary += buf;
    }
    const Eigen::Vector3d normal = axis_[0].cross(axis_[1]).normalized();
    out.centreMm = originMm_ + centre[0] * axis_[0] + centre[1] * axis_[1];
    Eigen::Matrix3d a;
    a.col(0) = axis_[0];
    a.col(1) = axis_[1];
    a.col(2) = normal;
    const Eigen::Vector3d diag(variance[0], variance[1], settings.edgeSigmaMm * settings.edgeSigmaMm);
    out.covarianceMm2 = a * diag.asDiagonal() * a.transpose();
    return out;
}

}  // namespace vgr
