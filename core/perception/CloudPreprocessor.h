#pragma once
// Pre-processing and the band-pass of the paper, on an organized CV_32FC3 cloud (mm).
//
// A point is valid when x, y, z are finite, z > 0 and z <= zMax: the sensor's (0,0,0) "no
// depth" has z = 0 and points deeper than zMax are false correspondences. preprocessCloud()
// writes that as NaN (for viewers and recordings); the per-frame step does not copy the cloud
// but applies the same test where it reads a point (pointIsValid), which the tests check equal.

#include "core/common/Status.h"

#include <opencv2/core/mat.hpp>

#include <cmath>
#include <string>

namespace vgr {

inline bool pointIsValid(const cv::Vec3f& p, double zMaxMm) {
    return p[2] > 0.0f && p[2] <= zMaxMm && std::isfinite(p[0]) && std::isfinite(p[1]);
}

// Checks that `cloud` is a non-empty CV_32FC3 and, when `left` is not empty, of the same size.
// `where` prefixes the message (e.g. "frame 12").
Status checkCloud(const cv::Mat& cloud, const cv::Mat& left, const std::string& where);

// Copies `cloud` into `out` with every invalid point replaced by (NaN, NaN, NaN). Returns the
// number of valid points. `out` is reused when it already has the right size and type.
int preprocessCloud(const cv::Mat& cloud, double zMaxMm, cv::Mat& out);

// One pass over the cloud: mask = 255 where the point is valid and |z - centre| <= halfWidth,
// else 0. `mask` (CV_8UC1) is reused. Returns the number of pixels in the band.
int bandPassMask(const cv::Mat& cloud, double zMaxMm, double centreMm, double halfWidthMm,
                 cv::Mat& mask);

}  // namespace vgr
