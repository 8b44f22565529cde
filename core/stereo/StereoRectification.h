#pragma once
// The rectification of a stereo pair, computed once: per-pixel maps that turn the raw left and
// right images into a row-aligned pair (cv::initUndistortRectifyMap from the calibration's K, D,
// R1/R2 and P1/P2), the rectified left camera's pinhole and baseline, and the Q matrix that
// turns a disparity into a point. A source that is already rectified has no maps.

#include "core/calibration/StereoCalibrator.h"
#include "core/camera/Frame.h"
#include "core/common/Status.h"

#include <opencv2/core/mat.hpp>

namespace vgr::stereo {

class StereoRectification {
  public:
    // From a stereo calibration (its R1, R2, P1, P2, Q, as stereoRectify gave them). Refuses a
    // vertical pair and a calibration without rectification, naming what is wrong.
    static Result<StereoRectification> fromCalibration(const calib::StereoCalibration& c);
    // A source whose images are already rectified: `pinhole` is the left camera's (fx = fy),
    // and the right camera stands `baselineMm` along its x axis.
    static StereoRectification alreadyRectified(const Intrinsics& pinhole);

    bool hasMaps() const { return !leftMap1_.empty(); }
    cv::Size imageSize() const { return size_; }
    // The rectified left camera: what the cloud's points project through.
    const Intrinsics& rectifiedIntrinsics() const { return rectified_; }
    // 4x4 CV_64F: [u, v, d, 1] -> [X, Y, Z, W] (mm once divided by W).
    const cv::Mat& q() const { return q_; }

    // Remaps both images (CV_8UC1 of imageSize()); without maps, the outputs share the inputs.
    void rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& leftOut,
                 cv::Mat& rightOut) const;

  private:
    cv::Size size_;
    Intrinsics rectified_;
    cv::Mat q_;
    cv::Mat leftMap1_, leftMap2_, rightMap1_, rightMap2_;
};

}  // namespace vgr::stereo
