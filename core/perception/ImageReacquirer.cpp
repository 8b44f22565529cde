#include "core/perception/ImageReacquirer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vgr {

namespace {

// A square of side 0.65 x the shorter side stays on the face whatever it is turned by
// (its half diagonal, 0.46 x the side, is inside the face's half width, 0.5 x).
constexpr double kSquareShare = 0.65;
constexpr int kMinTemplatePx = 9;
constexpr int kTemplateSamples = 32;

// The affine map from a window in the target's axes (scale 1 at the remembered depth, the
// window's centre on `centre`) to the image: turned by `turnRad`, scaled by `scale`.
cv::Matx23d toImage(cv::Point2d centre, double turnRad, double scale, cv::Size window) {
    const double c = std::cos(turnRad) * scale, s = std::sin(turnRad) * scale;
    const double ox = 0.5 * (window.width - 1), oy = 0.5 * (window.height - 1);
    return {c, -s, centre.x - (c * ox - s * oy), s, c, centre.y - (s * ox + c * oy)};
}

// The part of the image within `halfPx` of `centre`, smoothed for sampling it `stepPx` pixels
// apart (no aliasing of the printed pattern); `origin` is its top-left corner in the image.
void smoothedRegion(const cv::Mat& image, cv::Point2d centre, double halfPx, double stepPx,
                    cv::Mat& out, cv::Point& origin) {
    const cv::Rect want(static_cast<int>(std::floor(centre.x - halfPx)),
                        static_cast<int>(std::floor(centre.y - halfPx)),
                        static_cast<int>(std::ceil(2 * halfPx)) + 2,
                        static_cast<int>(std::ceil(2 * halfPx)) + 2);
    const cv::Rect roi = want & cv::Rect(0, 0, image.cols, image.rows);
    origin = roi.tl();
    if (roi.empty()) {
        out.release();
        return;
    }
    if (stepPx > 1.5)
        cv::GaussianBlur(image(roi), out, cv::Size(), 0.5 * stepPx);
    else
        image(roi).copyTo(out);
}

cv::Matx23d shifted(cv::Matx23d m, cv::Point origin) {
    m(0, 2) -= origin.x;
    m(1, 2) -= origin.y;
    return m;
}

}  // namespace

void ImageReacquirer::remember(const cv::Mat& leftGray, cv::Point2d centrePx, double yawRad,
                               double minorPx, double depthMm) {
    const double sidePx = kSquareShare * minorPx;
    if (leftGray.empty() || leftGray.type() != CV_8UC1 || !(sidePx >= kMinTemplatePx) ||
        !(depthMm > 0.0) || !std::isfinite(yawRad)) {
        template_.release();
        return;
    }
    const int samples = std::min(kTemplateSamples, static_cast<int>(sidePx));
    pixelPx_ = sidePx / samples;
    const cv::Size window(samples, samples);
    cv::Point origin;
    smoothedRegion(leftGray, centrePx, sidePx, pixelPx_, region_, origin);
    if (region_.empty()) {
        template_.release();
        return;
    }
    cv::warpAffine(region_, template_, shifted(toImage(centrePx, yawRad, pixelPx_, window), origin),
                   window, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
    depthMm_ = depthMm;
}

std::optional<ImageMatch> ImageReacquirer::find(const cv::Mat& leftGray, cv::Point2d predictedPx,
                                                double yawRad, double depthMm, double radiusPx,
                                                double minScore) const {
    if (template_.empty() || leftGray.empty() || leftGray.type() != CV_8UC1 || !(depthMm > 0.0) ||
        !std::isfinite(yawRad) || !(radiusPx > 0.0))
        return std::nullopt;
    const double scale = pixelPx_ * depthMm_ / depthMm;  // image pixels per template pixel
    // The major axis is known modulo 180 degrees; the printed face is not symmetric: both.
    std::optional<ImageMatch> best;
    for (const double turn : {0.0, CV_PI}) {
        const auto m = findTurned(leftGray, predictedPx, yawRad + turn, scale, radiusPx);
        if (m && (!best || m->score > best->score)) best = m;
    }
    if (!best || best->score < minScore) return std::nullopt;
    return best;
}

std::optional<ImageMatch> ImageReacquirer::findTurned(const cv::Mat& leftGray,
                                                      cv::Point2d predictedPx, double yawRad,
                                                      double scale, double radiusPx) const {
    // The search window, in the template's axes and scale: the template plus the radius
    // around it. The image is sampled into it turned and scaled as the target is now.
    const int reach = std::max(1, static_cast<int>(std::ceil(radiusPx / scale)));
    const cv::Size window(template_.cols + 2 * reach, template_.rows + 2 * reach);
    const cv::Matx23d map = toImage(predictedPx, yawRad, scale, window);
    cv::Point origin;
    smoothedRegion(leftGray, predictedPx, 0.75 * window.width * scale, scale, region_, origin);
    if (region_.empty()) return std::nullopt;
    cv::warpAffine(region_, search_, shifted(map, origin), window,
                   cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::matchTemplate(search_, template_, scores_, cv::TM_CCOEFF_NORMED);
    // Only offsets inside the radius count: the corners of the square window reach further.
    double best = -2.0;
    cv::Point bestAt;
    for (int y = 0; y < scores_.rows; ++y) {
        const float* row = scores_.ptr<float>(y);
        for (int x = 0; x < scores_.cols; ++x) {
            const double dx = x - reach, dy = y - reach;
            if (dx * dx + dy * dy > static_cast<double>(reach) * reach) continue;
            if (std::isfinite(row[x]) && row[x] > best) {
                best = row[x];
                bestAt = {x, y};
            }
        }
    }
    if (best < -1.0) return std::nullopt;
    // A template pixel spans several image pixels: the peak is refined to a fraction of one by
    // a parabola through it and its neighbours, on each axis.
    const auto refine = [](double before, double at, double after) {
        const double curvature = before - 2.0 * at + after;
        return curvature < 0.0 ? std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5) : 0.0;
    };
    double sx = 0.0, sy = 0.0;
    if (bestAt.x > 0 && bestAt.x + 1 < scores_.cols)
        sx = refine(scores_.at<float>(bestAt.y, bestAt.x - 1), best,
                    scores_.at<float>(bestAt.y, bestAt.x + 1));
    if (bestAt.y > 0 && bestAt.y + 1 < scores_.rows)
        sy = refine(scores_.at<float>(bestAt.y - 1, bestAt.x), best,
                    scores_.at<float>(bestAt.y + 1, bestAt.x));
    const cv::Point2d inWindow(bestAt.x + sx + 0.5 * (template_.cols - 1),
                               bestAt.y + sy + 0.5 * (template_.rows - 1));
    const cv::Point2d inImage(map(0, 0) * inWindow.x + map(0, 1) * inWindow.y + map(0, 2),
                              map(1, 0) * inWindow.x + map(1, 1) * inWindow.y + map(1, 2));
    return ImageMatch{inImage, best};
}

}  // namespace vgr
