#pragma once
// How good a disparity map is against the truth, as stereo benchmarks (Middlebury) count it:
// the share of judged pixels whose disparity is more than 1 px (and 2 px) off, a pixel the
// matcher left unmatched counting as bad; the mean error over the pixels it matched. And the
// reading of ground-truth disparity files: PNG (8 or 16 bit, value / scale, 0 = unknown) or PFM
// (float, infinity = unknown).

#include "core/common/Status.h"

#include <opencv2/core/mat.hpp>

#include <string>

namespace vgr::stereo {

struct DisparityFigures {
    long judged = 0;           // pixels with a known truth (inside the mask, if one was given)
    long matched = 0;          // of these, the ones the matcher matched
    double bad1 = 0.0;         // share of judged pixels with error > 1 px or unmatched
    double bad2 = 0.0;         // ... > 2 px or unmatched
    double meanErrorPx = 0.0;  // over matched judged pixels
    double matchedShare() const { return judged > 0 ? double(matched) / double(judged) : 0.0; }
};

// `disparityPx` CV_32F with `valid` CV_8U (as the pipeline gives them); `truthPx` CV_32F with
// unknown pixels <= 0 or not finite; `judge` (CV_8U, optional) limits the pixels judged.
DisparityFigures evaluateDisparity(const cv::Mat& disparityPx, const cv::Mat& valid,
                                   const cv::Mat& truthPx, const cv::Mat& judge = cv::Mat());

// A ground-truth disparity map in pixels (CV_32F), unknown = 0. PNG values are divided by
// `scale` (Middlebury's 8-bit quarter-size maps: 4; KITTI's 16-bit: 256); PFM values are taken
// as they are, times 1 / scale.
Result<cv::Mat> readGroundTruthDisparity(const std::string& path, double scale);

}  // namespace vgr::stereo
