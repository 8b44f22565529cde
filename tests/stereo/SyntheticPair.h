#pragma once
// Rectified stereo pairs with a known disparity, for the matcher's tests: a random texture
// seen as fronto-parallel layers (a background and rectangles nearer to the camera), the right
// image warped from the left with the nearer layer winning (each layer keeps its own texture,
// so what the left camera cannot see of a layer is still that layer's texture).

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <vector>

namespace vgr::stereo::test {

struct Layer {
    cv::Rect region;  // in the left image
    double disparityPx = 0.0;
};

struct SyntheticPair {
    cv::Mat left, right;  // CV_8UC1
    cv::Mat disparity;    // CV_32F, the true disparity of every left pixel
    cv::Mat visible;      // CV_8U, 255 where the left pixel is seen in the right image
};

// `background` disparity everywhere else; layers later in the list are nearer. Disparities may
// be fractional: the right image is resampled per row.
SyntheticPair makeLayeredPair(cv::Size size, double backgroundDisparityPx,
                              const std::vector<Layer>& layers, std::uint64_t seed);

// A matcher's disparity (pixels, CV_32F) and validity (CV_8U) against the pair's truth, where the
// truth is defined: pixels both cameras see, right of `leftBorderPx` (the search range), at
// least `borderPx` inside the image, and beyond `edgeMarginPx` of a depth edge (a block
// straddling one has no single true disparity).
struct TruthFigures {
    double matchedShare = 0.0;  // of the judged pixels
    double badShare = 0.0;      // of the matched ones, error > 1 px
    double meanErrorPx = 0.0;   // over the matched ones
};
TruthFigures judgeAgainstTruth(const cv::Mat& disparityPx, const cv::Mat& valid,
                               const SyntheticPair& truth, int leftBorderPx, int borderPx,
                               int edgeMarginPx);

}  // namespace vgr::stereo::test
