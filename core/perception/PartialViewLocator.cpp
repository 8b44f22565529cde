#include "core/perception/PartialViewLocator.h"

#include "core/perception/CloudPreprocessor.h"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace vgr {

const char* toString(EdgeKind kind) {
    switch (kind) {
        case EdgeKind::True:
            return "true";
        case EdgeKind::Occluded:
            return "occluded";
        case EdgeKind::ImageBorder:
            return "at the image border";
    }
    return "unknown";
}

bool isTextured(const cv::Mat& left, int u, int v, double minStd) {
    const int u0 = std::max(u - 2, 0), u1 = std::min(u + 2, left.cols - 1);
    const int v0 = std::max(v - 2, 0), v1 = std::min(v + 2, left.rows - 1);
    double sum = 0.0, sumSq = 0.0;
    int n = 0;
    for (int y = v0; y <= v1; ++y) {
        const std::uint8_t* row = left.ptr<std::uint8_t>(y);
        for (int x = u0; x <= u1; ++x) {
            sum += row[x];
            sumSq += double(row[x]) * row[x];
            ++n;
        }
    }
    const double mean = sum / n;
    return sumSq / n - mean * mean > minStd * minStd;
}

namespace {

constexpr double kUnconstrainedVarianceMm2 = 1e10;
constexpr int kMinPoints = 30;
constexpr int kMaxEdgeSamples = 64;
constexpr std::size_t kMaxBoundarySamples = 240;
constexpr int kMinTrueBoundarySamples = 24;
// A visible span within this fraction of the known length is the whole length (the extremes'
// own noise is a few mm on a 100 mm target).
constexpr double kFullSpanTolerance = 0.03;

}  // namespace

Status PartialViewLocator::collect(const PartialViewInput& in,
                                   const PartialViewSettings& settings) {
    if (in.cloud == nullptr || in.bandMask == nullptr || in.labels == nullptr ||
        in.cloud->type() != CV_32FC3 || in.bandMask->type() != CV_8UC1 ||
        in.labels->type() != CV_32S || in.bandMask->size() != in.cloud->size() ||
        in.labels->size() != in.cloud->size() ||
        (in.left != nullptr && (in.left->type() != CV_8UC1 || in.left->size() != in.cloud->size())))
        return Status::failure(
            "partial view: cloud, band mask, labels and left image must be CV_32FC3, CV_8UC1, "
            "CV_32S and CV_8UC1 of one size");
    const cv::Rect roi = in.blob.bbox & cv::Rect(0, 0, in.cloud->cols, in.cloud->rows);
    points_.clear();
    pixels_.clear();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int v = roi.y; v < roi.y + roi.height; ++v) {
        const auto* label = in.labels->ptr<int>(v);
        const auto* band = in.bandMask->ptr<std::uint8_t>(v);
        const auto* p = in.cloud->ptr<cv::Vec3f>(v);
        for (int u = roi.x; u < roi.x + roi.width; ++u) {
            if (label[u] != in.blob.label || band[u] == 0 || !pointIsValid(p[u], in.zMaxMm))
                continue;
            const Eigen::Vector3d q(p[u][0], p[u][1], p[u][2]);
            points_.push_back(q);
            pixels_.emplace_back(u, v);
            sum += q;
        }
    }
    if (static_cast<int>(points_.size()) < kMinPoints)
        return Status::failure("partial view: blob " + std::to_string(in.blob.id) + " has " +
                               std::to_string(points_.size()) +
                               " valid points in the band, fewer than " +
                               std::to_string(kMinPoints));
    originMm_ = sum / static_cast<double>(points_.size());
    axis_[0] = in.axes.col(0).normalized();
    axis_[1] = in.axes.col(1).normalized();
    refineAxes(in, settings);
    for (int k = 0; k < 2; ++k) {
        s_[k].resize(points_.size());
        for (std::size_t i = 0; i < points_.size(); ++i)
            s_[k][i] = (points_[i] - originMm_).dot(axis_[k]);
    }
    return Status::success();
}

Eigen::Vector2d PartialViewLocator::imageDirection(const Eigen::Vector3d& a) const {
    // Perspective: the image direction of a 3-D direction at the origin is d(x/z), d(y/z).
    return {a.x() - originMm_.x() / originMm_.z() * a.z(),
            a.y() - originMm_.y() / originMm_.z() * a.z()};
}

Result<double> PartialViewLocator::trueEdgeAngle(const PartialViewInput& in,
                                                 const PartialViewSettings& settings) {
    // The sides of a rectangle point two ways, 90 degrees apart: their normals' angles, times
    // four, agree. Averaged over the boundary pixels whose outside is background (true edges),
    // they give the target's orientation however much of it an occluder cuts away.
    const cv::Rect image(0, 0, in.cloud->cols, in.cloud->rows);
    const cv::Rect roi = cv::Rect(in.blob.bbox.x - 3, in.blob.bbox.y - 3, in.blob.bbox.width + 6,
                                  in.blob.bbox.height + 6) &
                         image;
    cv::compare((*in.labels)(roi), in.blob.label, roiMask_, cv::CMP_EQ);
    roiMask_.convertTo(smooth_, CV_32F, 1.0 / 255.0);
    cv::GaussianBlur(smooth_, smooth_, cv::Size(5, 5), 1.2);
    cv::Sobel(smooth_, gradX_, CV_32F, 1, 0, 3);
    cv::Sobel(smooth_, gradY_, CV_32F, 0, 1, 3);
    boundary_.clear();
    for (int y = 0; y < roi.height; ++y) {
        const std::uint8_t* row = roiMask_.ptr<std::uint8_t>(y);
        for (int x = 0; x < roi.width; ++x) {
            if (row[x] == 0) continue;
            const bool inner = x > 0 && y > 0 && x + 1 < roi.width && y + 1 < roi.height &&
                               row[x - 1] && row[x + 1] && roiMask_.at<std::uint8_t>(y - 1, x) &&
                               roiMask_.at<std::uint8_t>(y + 1, x);
            if (!inner) boundary_.emplace_back(x, y);
        }
    }
    const std::size_t stride = std::max<std::size_t>(1, boundary_.size() / kMaxBoundarySamples);
    double c = 0.0, s = 0.0;
    int used = 0;
    for (std::size_t i = 0; i < boundary_.size(); i += stride) {
        const cv::Point2i q = boundary_[i];
        const Eigen::Vector2d g(gradX_.at<float>(q), gradY_.at<float>(q));
        if (g.norm() < 1e-3) continue;
        const Eigen::Vector2d outward = -g.normalized();
        if (classifyBeyond(in, settings, q + roi.tl(), outward) != EdgeKind::True) continue;
        const double angle = 4.0 * std::atan2(outward.y(), outward.x());
        c += std::cos(angle);
        s += std::sin(angle);
        ++used;
    }
    if (used < kMinTrueBoundarySamples || std::hypot(c, s) < 0.6 * used)
        return Result<double>::failure(
            "partial view: too few straight true edges for the orientation");
    return 0.25 * std::atan2(s, c);
}

void PartialViewLocator::refineAxes(const PartialViewInput& in,
                                    const PartialViewSettings& settings) {
    const Eigen::Vector3d u = axis_[0], v = axis_[1];
    const Eigen::Vector2d du = imageDirection(u), dv = imageDirection(v);
    // Rotating toward v turns the image direction one way or the other, by the view.
    const double handedness = du.x() * dv.y() - du.y() * dv.x() >= 0.0 ? 1.0 : -1.0;
    auto turn = [&](double a) {
        axis_[0] = std::cos(a) * u + std::sin(a) * v;
        axis_[1] = -std::sin(a) * u + std::cos(a) * v;
        axisCorrectionRad_ = a;
    };
    axisFromEdges_ = false;
    if (const auto sideAngle = trueEdgeAngle(in, settings)) {
        // The side nearest the given major axis, within +-45 degrees.
        const double given = std::atan2(du.y(), du.x());
        double delta = std::remainder(sideAngle.value() - given, 0.5 * std::numbers::pi);
        turn(handedness * delta);
        axisFromEdges_ = true;
        return;
    }
    // No true edges to go by: the held or predicted yaw is a few degrees off after a turn, and
    // a few degrees tilt the spans by several millimetres. The target's own orientation is where
    // its visible part's oriented bounding box is smallest (an occluder's cut only removes
    // area), searched within +-kSearchDeg of the given axes.
    constexpr int kSearchDeg = 15;
    double bestArea = std::numeric_limits<double>::infinity();
    int bestDeg = 0;
    for (int deg = -kSearchDeg; deg <= kSearchDeg; ++deg) {
        const double a = deg * std::numbers::pi / 180.0;
        const Eigen::Vector3d au = std::cos(a) * u + std::sin(a) * v,
                              av = -std::sin(a) * u + std::cos(a) * v;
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
    turn(bestDeg * std::numbers::pi / 180.0);
}

PartialViewLocator::Extremes PartialViewLocator::extremes() {
    // The k-th extreme rather than the extreme: a stray point must not move an edge.
    Extremes e;
    e.originMm = originMm_;
    const std::size_t n = points_.size();
    const std::size_t k = std::clamp<std::size_t>(n / 1000, 2, 8);
    for (int a = 0; a < 2; ++a) {
        scratch_ = s_[a];
        std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(k),
                         scratch_.end());
        e.lo[a] = scratch_[k];
        std::nth_element(scratch_.begin(), scratch_.end() - 1 - static_cast<std::ptrdiff_t>(k),
                         scratch_.end());
        e.hi[a] = scratch_[n - 1 - k];
    }
    return e;
}

EdgeKind PartialViewLocator::classifyBeyond(const PartialViewInput& in,
                                            const PartialViewSettings& settings, cv::Point2i start,
                                            const Eigen::Vector2d& dir) const {
    const double nearLimit = in.bandCentreMm - in.bandHalfWidthMm;
    int plainRun = 0, outside = 0;  // pixels walked past the target
    for (int step = 1; step <= settings.occluderSearchPx; ++step) {
        const int u = static_cast<int>(std::lround(start.x + dir.x() * step));
        const int v = static_cast<int>(std::lround(start.y + dir.y() * step));
        if (u < 0 || v < 0 || u >= in.cloud->cols || v >= in.cloud->rows)
            return EdgeKind::ImageBorder;
        if (in.labels->at<int>(v, u) == in.blob.label) continue;  // still on the target
        ++outside;
        const cv::Vec3f& p = in.cloud->at<cv::Vec3f>(v, u);
        if (pointIsValid(p, in.zMaxMm))
            // Nearer: the occluder covers this side. At the target's height or farther: the
            // edge borders something else, not an occluder.
            return p[2] < nearLimit ? EdgeKind::Occluded : EdgeKind::True;
        // No depth: the plain table, or the target going on where the right camera cannot see
        // it. Without the left image, look on for a point with depth. A printed pattern has
        // plain cells a few pixels wide, so plain counts only after a run of plain pixels.
        if (in.left == nullptr || outside <= settings.textureMarginPx) continue;
        if (isTextured(*in.left, u, v, settings.minTextureStdGrey)) return EdgeKind::Occluded;
        if (++plainRun >= settings.plainRunPx) return EdgeKind::True;
    }
    return EdgeKind::True;  // nothing nearer within reach
}

double PartialViewLocator::occludedShareOf(const PartialViewInput& in,
                                           const PartialViewSettings& settings, int axis, bool low,
                                           double extremeMm, double& borderShare) {
    // The axis's direction in the image at the blob (perspective: d(x/z), d(y/z)).
    Eigen::Vector2d dir = imageDirection(axis_[axis]);
    if (dir.norm() < 1e-9) {
        borderShare = 1.0;
        return 1.0;
    }
    dir.normalize();
    if (low) dir = -dir;

    int onEdge = 0;
    for (double s : s_[axis])
        if (low ? s <= extremeMm + settings.edgeBandMm : s >= extremeMm - settings.edgeBandMm)
            ++onEdge;
    const int stride = std::max(1, onEdge / kMaxEdgeSamples);
    int sampled = 0, occluded = 0, border = 0, seen = 0;
    for (std::size_t i = 0; i < s_[axis].size(); ++i) {
        const double s = s_[axis][i];
        if (!(low ? s <= extremeMm + settings.edgeBandMm : s >= extremeMm - settings.edgeBandMm))
            continue;
        if (seen++ % stride != 0) continue;
        ++sampled;
        switch (classifyBeyond(in, settings, pixels_[i], dir)) {
            case EdgeKind::ImageBorder:
                ++border;
                break;
            case EdgeKind::Occluded:
                ++occluded;
                break;
            case EdgeKind::True:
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

Result<Eigen::Vector2d> PartialViewLocator::visibleSpanMm(const PartialViewInput& input,
                                                          const PartialViewSettings& settings) {
    if (Status s = collect(input, settings); !s)
        return Result<Eigen::Vector2d>::failure(s.message());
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
    if (Status s = collect(in, settings); !s) return R::failure(s.message());
    const Extremes e = extremes();

    PartialViewEstimate out;
    out.axisCorrectionRad = axisCorrectionRad_;
    out.axisFromEdges = axisFromEdges_;
    const Eigen::Vector2d major = imageDirection(axis_[0]);
    out.imageAxisRad = std::atan2(major.y(), major.x());
    const char* axisName[2] = {"major", "minor"};
    double centre[2], variance[2];
    const double oneEdgeVariance = settings.edgeSigmaMm * settings.edgeSigmaMm +
                                   0.25 * settings.sizeSigmaMm * settings.sizeSigmaMm;
    for (int k = 0; k < 2; ++k) {
        const double length = in.sizeMm[k];
        const double span = e.hi[k] - e.lo[k];
        out.visibleSpanMm[k] = span;
        const double predicted = (in.predictedMm - originMm_).dot(axis_[k]);
        bool isTrue[2];
        for (int side = 0; side < 2; ++side) {
            double borderShare = 0.0;
            const double share = occludedShareOf(in, settings, k, side == 0,
                                                 side == 0 ? e.lo[k] : e.hi[k], borderShare);
            out.occludedShare[2 * k + side] = share;
            EdgeKind kind = EdgeKind::True;
            if (borderShare > settings.maxOccludedEdgeShare)
                kind = EdgeKind::ImageBorder;
            else if (share > settings.maxOccludedEdgeShare)
                kind = EdgeKind::Occluded;
            out.edges[2 * k + side] = kind;
            isTrue[side] = kind == EdgeKind::True;
        }
        const double fromLow = e.lo[k] + 0.5 * length, fromHigh = e.hi[k] - 0.5 * length;
        std::string how;
        centre[k] = predicted;
        variance[k] = kUnconstrainedVarianceMm2;
        if (span > length * settings.maxSpanRatio) {
            how = "visible span longer than the target: not used";
        } else if (std::abs(span - length) <= kFullSpanTolerance * length) {
            // The whole length is in depth: its extremes are the target's own edges, whatever
            // lies beyond them (no depth at close range, where the untextured table and the
            // holes of a near view make every edge look hidden).
            centre[k] = 0.5 * (e.lo[k] + e.hi[k]);
            const double slack = length - span;
            variance[k] = 0.5 * settings.edgeSigmaMm * settings.edgeSigmaMm + 0.25 * slack * slack;
            how = "full length in view: midpoint of its extremes";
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
            how = low ? "short span, low edge nearer the prediction"
                      : "short span, high edge nearer the prediction";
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
        (k == 0 ? out.majorConstrained : out.minorConstrained) =
            variance[k] < kUnconstrainedVarianceMm2;
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s%s: edges %s/%s, span %.1f of %.1f mm, %s",
                      k == 0 ? "" : "; ", axisName[k], toString(out.edges[2 * k]),
                      toString(out.edges[2 * k + 1]), span, length, how.c_str());
        out.summary += buf;
    }
    const Eigen::Vector3d normal = axis_[0].cross(axis_[1]).normalized();
    out.centreMm = originMm_ + centre[0] * axis_[0] + centre[1] * axis_[1];
    Eigen::Matrix3d a;
    a.col(0) = axis_[0];
    a.col(1) = axis_[1];
    a.col(2) = normal;
    const Eigen::Vector3d diag(variance[0], variance[1],
                               settings.edgeSigmaMm * settings.edgeSigmaMm);
    out.covarianceMm2 = a * diag.asDiagonal() * a.transpose();
    return out;
}

}  // namespace vgr
