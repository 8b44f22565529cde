#include "core/stereo/StereoRectification.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace vgr::stereo {

namespace {

bool isMatrix(const cv::Mat& m, int rows, int cols) {
    return !m.empty() && m.rows == rows && m.cols == cols;
}

}  // namespace

Result<StereoRectification> StereoRectification::fromCalibration(
    const calib::StereoCalibration& c) {
    using R = Result<StereoRectification>;
    if (c.imageSize.width <= 0 || c.imageSize.height <= 0)
        return R::failure("the calibration has no image size");
    for (const auto& [name, m, rows, cols] : {std::tuple{"K1", &c.K1, 3, 3},
                                              {"K2", &c.K2, 3, 3},
                                              {"R1", &c.R1, 3, 3},
                                              {"R2", &c.R2, 3, 3},
                                              {"P1", &c.P1, 3, 4},
                                              {"P2", &c.P2, 3, 4},
                                              {"Q", &c.Q, 4, 4}})
        if (!isMatrix(*m, rows, cols))
            return R::failure(std::string(name) + " is missing or not " + std::to_string(rows) +
                              "x" + std::to_string(cols) + " (is the calibration rectified?)");
    cv::Mat p1, p2, q;
    c.P1.convertTo(p1, CV_64F);
    c.P2.convertTo(p2, CV_64F);
    c.Q.convertTo(q, CV_64F);
    const double f = p1.at<double>(0, 0);
    if (!(f > 0.0)) return R::failure("P1: the focal length is not positive");
    // stereoRectify puts -f*B in P2(0,3) for a horizontal pair, -f*B in P2(1,3) for a vertical.
    if (std::abs(p2.at<double>(1, 3)) > 1e-6 * std::abs(p2.at<double>(0, 3)) + 1e-9)
        return R::failure(
            "P2: a vertical stereo pair (P2(1,3) != 0); only a horizontal pair "
            "is matched");
    const double baseline = -p2.at<double>(0, 3) / p2.at<double>(0, 0);
    if (!(baseline > 0.0))
        return R::failure("P2: the right camera is not to the right of the left one (baseline " +
                          std::to_string(baseline) + " mm)");
    StereoRectification r;
    r.size_ = c.imageSize;
    r.rectified_.width = c.imageSize.width;
    r.rectified_.height = c.imageSize.height;
    r.rectified_.fx = f;
    r.rectified_.fy = p1.at<double>(1, 1);
    r.rectified_.cx = p1.at<double>(0, 2);
    r.rectified_.cy = p1.at<double>(1, 2);
    r.rectified_.baselineMm = baseline;
    r.q_ = q;
    // Fixed-point maps: remap runs about twice as fast on them as on float maps.
    cv::initUndistortRectifyMap(c.K1, c.D1, c.R1, c.P1, c.imageSize, CV_16SC2, r.leftMap1_,
                                r.leftMap2_);
    cv::initUndistortRectifyMap(c.K2, c.D2, c.R2, c.P2, c.imageSize, CV_16SC2, r.rightMap1_,
                                r.rightMap2_);
    return r;
}

StereoRectification StereoRectification::alreadyRectified(const Intrinsics& pinhole) {
    StereoRectification r;
    r.size_ = cv::Size(pinhole.width, pinhole.height);
    r.rectified_ = pinhole;
    // OpenCV's Q for a horizontal pair with equal principal points (CALIB_ZERO_DISPARITY).
    r.q_ = (cv::Mat_<double>(4, 4) << 1, 0, 0, -pinhole.cx, 0, 1, 0, -pinhole.cy, 0, 0, 0,
            pinhole.fx, 0, 0, 1.0 / pinhole.baselineMm, 0);
    return r;
}

void StereoRectification::rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& leftOut,
                                  cv::Mat& rightOut) const {
    if (!hasMaps()) {
        leftOut = left;
        rightOut = right;
        return;
    }
    cv::remap(left, leftOut, leftMap1_, leftMap2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::remap(right, rightOut, rightMap1_, rightMap2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

}  // namespace vgr::stereo
