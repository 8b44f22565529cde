#pragma once
// What the Stereo tab draws from a frame: the disparity in colour (OpenCV's turbo colour map
// over the matcher's search range, unmatched pixels black) with its colour scale, a grey image
// as a QImage, and the share of matched pixels.

#include <QImage>

#include <opencv2/core/mat.hpp>

namespace vgr::ui {

// `disparityPx` is CV_32F in pixels, 0 where unmatched; [minDisparity, maxDisparity] spans
// the colour map (near: red, far: blue).
QImage colouredDisparity(const cv::Mat& disparityPx, int minDisparity, int maxDisparity);
// The colour scale as a vertical bar, `height` px high: maxDisparity at the top.
QImage disparityScale(int width, int height);
// A CV_8UC1 image as a grey QImage (a deep copy: the frame's buffer is not kept).
QImage greyImage(const cv::Mat& image);
// The share of pixels with a disparity (> 0) inside `region` (the whole map when empty);
// nothing in the region: 0.
double matchedShare(const cv::Mat& disparityPx, const cv::Rect& region = cv::Rect());

}  // namespace vgr::ui
