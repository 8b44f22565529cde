#pragma once
// Stereo calibration from board views: each camera alone (cv::calibrateCamera), then both
// together (cv::stereoCalibrate, starting from the single-camera results) and the rectification
// (cv::stereoRectify). Views that cannot be used, or whose reprojection error stands out from the
// others, are rejected with their reason, and the calibration is repeated without them.

#include "core/calibration/BoardDetector.h"
#include "core/calibration/CalibrationBoard.h"
#include "core/common/Status.h"

#include <opencv2/core/mat.hpp>

#include <functional>
#include <string>
#include <vector>

namespace vgr::calib {

// One stereo view of the board: where it was seen in each image.
struct StereoSample {
    std::string name;  // e.g. the left image's file name
    cv::Size leftSize, rightSize;
    BoardDetection left, right;
};

struct ViewError {
    std::string name;
    int corners = 0;
    double leftPx = 0.0;  // RMS reprojection error of this view in the stereo solution
    double rightPx = 0.0;
    double epipolarRmsPx = 0.0;  // RMS row difference of its corners after rectification
    double epipolarMaxPx = 0.0;
};

struct RejectedView {
    std::string name;
    std::string reason;
};

struct StereoCalibration {
    CalibrationBoard board;
    cv::Size imageSize;
    cv::Mat K1, D1, K2, D2;  // CV_64F: 3x3, 1x5
    cv::Mat R, T, E, F;      // right camera from left: x_right = R * x_left + T (mm)
    cv::Mat R1, R2, P1, P2, Q;
    double rms = 0.0;      // stereo RMS reprojection error, px
    double leftRms = 0.0;  // single-camera RMS errors, px (absent when intrinsics were fixed)
    double rightRms = 0.0;
    bool intrinsicsFixed = false;
    double epipolarRmsPx = 0.0;  // over all corners of the kept views
    std::vector<ViewError> views;
    std::vector<RejectedView> rejected;

    double baselineMm() const;
};

struct StereoCalibrationOptions {
    // Keep these intrinsics (from an earlier calibration) and solve only for R and T.
    bool fixIntrinsics = false;
    cv::Mat K1, D1, K2, D2;
    int minimumViews = 4;
    // A view whose error exceeds max(outlierFloorPx, outlierFactor * median of the views) is
    // rejected as an outlier (a mis-detected or blurred view).
    double outlierFactor = 3.0;
    double outlierFloorPx = 1.0;
    // Called from the calibrating thread with 0..1 and what is being done.
    std::function<void(double, const std::string&)> progress;
};

// Pairs the detections of each sample (common corner ids; a chessboard seen in opposite corner
// orders in the two images is put in the same order) and rejects samples that cannot be used.
struct PreparedSamples {
    std::vector<StereoSample> usable;
    std::vector<RejectedView> rejected;
};
PreparedSamples prepareSamples(const std::vector<StereoSample>& samples,
                               const BoardDetector& detector);

Result<StereoCalibration> calibrateStereo(const std::vector<StereoSample>& samples,
                                          const BoardDetector& detector,
                                          const StereoCalibrationOptions& options = {});

// Rectifies matched corners: RMS and maximum of the row difference between the images, px.
struct EpipolarError {
    double rmsPx = 0.0;
    double maxPx = 0.0;
};
EpipolarError epipolarError(const StereoCalibration& calibration,
                            const std::vector<cv::Point2f>& left,
                            const std::vector<cv::Point2f>& right);

// Triangulates matched corners and measures the board's mean square size, mm: a check of the
// calibration's scale while the board is in view. Needs corner ids on a known board.
Result<double> measureSquareSizeMm(const StereoCalibration& calibration, const BoardDetection& left,
                                   const BoardDetection& right);

}  // namespace vgr::calib
