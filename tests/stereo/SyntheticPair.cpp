#include "tests/stereo/SyntheticPair.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vgr::stereo::test {

namespace {

// A texture a matcher can lock on: blobs of a few pixels, blurred a little, full contrast.
cv::Mat texture(cv::Size size, cv::RNG& rng) {
    cv::Mat coarse(size.height / 2 + 1, size.width / 2 + 1, CV_8U);
    rng.fill(coarse, cv::RNG::UNIFORM, 0, 256);
    cv::Mat fine;
    cv::resize(coarse, fine, cv::Size(coarse.cols * 2, coarse.rows * 2), 0, 0, cv::INTER_LINEAR);
    cv::GaussianBlur(fine, fine, cv::Size(3, 3), 0.7);
    return fine(cv::Rect(0, 0, size.width, size.height)).clone();
}

}  // namespace

SyntheticPair makeLayeredPair(cv::Size size, double backgroundDisparityPx,
                              const std::vector<Layer>& layers, std::uint64_t seed) {
    cv::RNG rng(seed);
    SyntheticPair p;
    // Each layer has its own texture, as separate objects do; the left view shows them.
    std::vector<cv::Mat> textures;
    textures.push_back(texture(size, rng));
    for (std::size_t i = 0; i < layers.size(); ++i) textures.push_back(texture(size, rng));
    cv::Mat layerOf(size, CV_32S, cv::Scalar(0));
    p.disparity = cv::Mat(size, CV_32F, cv::Scalar(backgroundDisparityPx));
    for (std::size_t i = 0; i < layers.size(); ++i) {
        layerOf(layers[i].region).setTo(static_cast<int>(i + 1));
        p.disparity(layers[i].region).setTo(layers[i].disparityPx);
    }
    // A layer's texture is fixed to the layer, so the left pixel (u, v) of layer k shows
    // texture k at (u, v); the right pixel (x, v) shows, of the layers covering it, the nearest:
    // layer k covers right x when x + d_k falls inside its left region.
    p.left = cv::Mat(size, CV_8U);
    for (int v = 0; v < size.height; ++v)
        for (int u = 0; u < size.width; ++u)
            p.left.at<std::uint8_t>(v, u) =
                textures[static_cast<std::size_t>(layerOf.at<int>(v, u))].at<std::uint8_t>(v, u);
    p.right = cv::Mat(size, CV_8U);
    const auto sample = [](const cv::Mat& t, double x, int v) {
        const int x0 = static_cast<int>(std::floor(x));
        const double a = x - x0;
        const int xa = std::clamp(x0, 0, t.cols - 1), xb = std::clamp(x0 + 1, 0, t.cols - 1);
        return (1.0 - a) * t.at<std::uint8_t>(v, xa) + a * t.at<std::uint8_t>(v, xb);
    };
    for (int v = 0; v < size.height; ++v) {
        for (int x = 0; x < size.width; ++x) {
            double value = -1.0;
            for (int k = static_cast<int>(layers.size()); k >= 0 && value < 0.0; --k) {
                const double d = k == 0 ? backgroundDisparityPx
                                        : layers[static_cast<std::size_t>(k - 1)].disparityPx;
                const double u = x + d;
                const bool inside = k == 0
                                        ? true
                                        : layers[static_cast<std::size_t>(k - 1)].region.contains(
                                              cv::Point(static_cast<int>(std::lround(u)), v));
                if (!inside) continue;
                // Layers in front of this one at u hide it from the left camera: then the
                // right pixel shows this layer at a place the left image does not see.
                value = sample(textures[static_cast<std::size_t>(k)], u, v);
            }
            p.right.at<std::uint8_t>(v, x) = static_cast<std::uint8_t>(std::lround(value));
        }
    }
    // A left pixel is seen by the right camera when its right position shows its own layer.
    p.visible = cv::Mat(size, CV_8U, cv::Scalar(0));
    for (int v = 0; v < size.height; ++v) {
        for (int u = 0; u < size.width; ++u) {
            const int k = layerOf.at<int>(v, u);
            const double x = u - p.disparity.at<float>(v, u);
            if (x < 0.0) continue;
            bool hidden = false;
            for (int n = k + 1; n <= static_cast<int>(layers.size()) && !hidden; ++n) {
                const Layer& l = layers[static_cast<std::size_t>(n - 1)];
                hidden = l.region.contains(
                    cv::Point(static_cast<int>(std::lround(x + l.disparityPx)), v));
            }
            if (!hidden) p.visible.at<std::uint8_t>(v, u) = 255;
        }
    }
    return p;
}

TruthFigures judgeAgainstTruth(const cv::Mat& disparityPx, const cv::Mat& valid,
                               const SyntheticPair& p, int leftBorderPx, int borderPx,
                               int edgeMarginPx) {
    cv::Mat dx, dy;
    cv::Sobel(p.disparity, dx, CV_32F, 1, 0);
    cv::Sobel(p.disparity, dy, CV_32F, 0, 1);
    cv::Mat edges = (cv::abs(dx) + cv::abs(dy)) > 0.5;
    cv::dilate(edges, edges, cv::Mat(), cv::Point(-1, -1), edgeMarginPx);
    double judged = 0, matched = 0, bad = 0, sum = 0;
    for (int v = borderPx; v < p.left.rows - borderPx; ++v)
        for (int u = leftBorderPx; u < p.left.cols - borderPx; ++u) {
            if (!p.visible.at<std::uint8_t>(v, u) || edges.at<std::uint8_t>(v, u)) continue;
            ++judged;
            if (!valid.at<std::uint8_t>(v, u)) continue;
            ++matched;
            const double e = std::abs(disparityPx.at<float>(v, u) - p.disparity.at<float>(v, u));
            sum += e;
            if (e > 1.0) ++bad;
        }
    TruthFigures f;
    f.matchedShare = matched / std::max(judged, 1.0);
    f.badShare = bad / std::max(matched, 1.0);
    f.meanErrorPx = sum / std::max(matched, 1.0);
    return f;
}

}  // namespace vgr::stereo::test
