#pragma once
// Stereo steps built on opencv_contrib, for vgr-bench --stereo to judge beside the product's
// matchers (issue 15): full-frame SGBM followed by ximgproc's DisparityWLSFilter, and the
// census-based matchers of the stereo module (StereoBinarySGBM, StereoBinaryBM). Each is a whole
// stereo step as StereoPipeline::process is (remap, match, the same texture filter, reprojection
// of matched pixels) and leaves its result in the same form: disparity in pixels, 0 and not
// valid where unmatched. Only the bench links opencv_ximgproc and opencv_stereo.

#include "core/stereo/StereoPipeline.h"

#include <opencv2/core/mat.hpp>

#include <functional>
#include <string>

namespace vgr::bench {

// One stereo step over a pair of the rectification's size.
using StereoStep =
    std::function<void(const cv::Mat& left, const cv::Mat& right, stereo::StereoResult& out)>;

struct WlsOptions {
    double lambda = 8000.0;  // the filter's regularization, ximgproc's "typical value"
    double sigmaColor = 1.5;
    // A pixel is kept only where the filter's left-right confidence (0..255) is at least this;
    // 0 keeps every pixel the filter fills.
    float minConfidence = 0.0f;
};

// SGBM (the settings' mode), a right-view SGBM from createRightMatcher, and
// createDisparityWLSFilter's confidence-weighted filter. The filter sets the left matcher's
// uniquenessRatio to 0 and turns its left-right check and speckle filter off, as it documents.
StereoStep wlsFilteredSgbmStep(const stereo::StereoRectification& rectification,
                               const stereo::StereoMatcherSettings& settings,
                               const WlsOptions& wls);

// cv::stereo::StereoBinarySGBM (census costs, SGM paths) with the settings' block size, P1, P2,
// uniqueness, left-right check and speckle filter.
StereoStep binarySgbmStep(const stereo::StereoRectification& rectification,
                          const stereo::StereoMatcherSettings& settings);

// cv::stereo::StereoBinaryBM (census costs, block aggregation): the census window is the
// settings' block size, the aggregation window `aggregationWindow`.
StereoStep binaryBmStep(const stereo::StereoRectification& rectification,
                        const stereo::StereoMatcherSettings& settings, int aggregationWindow);

}  // namespace vgr::bench
