#pragma once
// An organized test cloud with a known pattern: every seventh diagonal unmeasured (0, 0, 0), the
// rest at x = 1.5 c, y = -0.5 r, z = 600 + c mm, so a reader's output can be checked point by
// point.

#include <opencv2/core.hpp>

namespace vgr::test {

inline cv::Mat makeCloud(int w, int h) {
    cv::Mat cloud(h, w, CV_32FC3);
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c)
            cloud.at<cv::Vec3f>(r, c) =
                (r + c) % 7 == 0 ? cv::Vec3f(0, 0, 0) : cv::Vec3f(c * 1.5f, r * -0.5f, 600.0f + c);
    return cloud;
}

}  // namespace vgr::test
