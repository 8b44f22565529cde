#pragma once
// One OpenCV matcher (StereoSGBM or StereoBM) made from the settings once, and the conversion
// of its output: OpenCV gives disparity x 16 in CV_16S, with (minDisparity - 1) x 16 on pixels
// it did not match; this turns that into disparity in pixels (CV_32F) and a validity mask.

#include "core/stereo/StereoMatcherSettings.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/mat.hpp>

namespace vgr::stereo {

// OpenCV's StereoSGBM in the settings' mode (SGBM, HH or 3WAY) with every SGBM parameter of
// the settings: the one place they are handed to OpenCV.
cv::Ptr<cv::StereoSGBM> createSgbm(const StereoMatcherSettings& settings);

class DisparityMatcher {
  public:
    // The settings must be valid (validate()).
    explicit DisparityMatcher(const StereoMatcherSettings& settings);

    const StereoMatcherSettings& settings() const { return settings_; }

    // Matches rectified CV_8UC1 images into OpenCV's fixed-point disparity (CV_16S, x 16).
    // `minDisparity` and `numDisparities` (a multiple of 16) override the settings' band for
    // this call: a region matched around a known depth searches only its band.
    void computeFixedPoint(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16,
                           int minDisparity, int numDisparities);
    void computeFixedPoint(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16) {
        computeFixedPoint(left, right, disparity16, settings_.minDisparity,
                          settings_.numDisparities);
    }

  private:
    StereoMatcherSettings settings_;
    cv::Ptr<cv::StereoSGBM> sgbm_;
    cv::Ptr<cv::StereoBM> bm_;
};

// Fixed point to pixels: `disparityPx` (CV_32F) is the disparity where OpenCV matched a pixel
// with a positive disparity at or above `minDisparity`, else 0; `valid` (CV_8U) is 255 there.
// The sentinel (minDisparity - 1) x 16, and anything below the band, is never a match.
void fixedPointToPixels(const cv::Mat& disparity16, int minDisparity, cv::Mat& disparityPx,
                        cv::Mat& valid);

// StereoBM's texture filter for the SGBM matchers, which have none: a pixel whose blockSize
// window in the rectified left image sums less than `settings.textureThreshold` of horizontal
// Sobel response (clipped to preFilterCap, as BM's prefilter does) is not a match. SGBM's paths
// carry a match across a plain surface (an untextured table) from its textured neighbours;
// such a match is a guess. Clears `valid` (and zeroes `disparityPx`) there. Nothing for BM
// (OpenCV applies it) or a threshold of 0.
void dropUntexturedMatches(const cv::Mat& left, const StereoMatcherSettings& settings,
                           cv::Mat& disparityPx, cv::Mat& valid);

}  // namespace vgr::stereo
