#include "tests/bench/BandPassAlternatives.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace vgr::bench {

int inRangeBandPass(const cv::Mat& cloud, double zMaxMm, double centreMm, double halfWidthMm,
                    cv::Mat& mask) {
    constexpr double kFloatMax = std::numeric_limits<float>::max();
    const double lo = std::max(centreMm - halfWidthMm,
                               static_cast<double>(std::numeric_limits<float>::denorm_min()));
    const double hi = std::min(centreMm + halfWidthMm, zMaxMm);
    cv::inRange(cloud, cv::Scalar(-kFloatMax, -kFloatMax, lo), cv::Scalar(kFloatMax, kFloatMax, hi),
                mask);
    return cv::countNonZero(mask);
}

}  // namespace vgr::bench
