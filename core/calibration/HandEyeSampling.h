#pragma once
// What the hand-eye command and the hand-eye page share between seeing the board and solving:
// where to pivot the pose plan (the board as the camera sees it at the start), and a hand-eye
// sample from a board view and the flange pose it was taken at.

#include "core/calibration/BoardDetector.h"
#include "core/calibration/HandEyeCalibrator.h"
#include "core/common/Status.h"
#include "core/geometry/Pose.h"

#include <opencv2/core/mat.hpp>

namespace vgr::calib {

// The centre of the board's corners in the camera frame (mm), from one view: the point the
// plan's tilts turn about. Before the mount is known it is taken as a point in the flange frame;
// a pivot off by the mount's offset (tens of mm) still keeps the board in view.
Result<Eigen::Vector3d> boardCentreInCamera(const CalibrationBoard& board,
                                            const BoardDetection& view, const cv::Mat& cameraMatrix,
                                            const cv::Mat& distortion);

// A hand-eye sample: the board's pose from its corners in the left image (with the calibrated
// left camera) and the flange pose the robot reported while it stood still for the image.
Result<HandEyeSample> makeHandEyeSample(const CalibrationBoard& board, const BoardDetection& left,
                                        const Pose& flangeInBase, const cv::Mat& cameraMatrix,
                                        const cv::Mat& distortion);

// The intrinsics of an ideal pinhole camera (no distortion), for a first look before the
// stereo pair is calibrated.
cv::Mat pinholeCameraMatrix(double fx, double fy, double cx, double cy);

}  // namespace vgr::calib
