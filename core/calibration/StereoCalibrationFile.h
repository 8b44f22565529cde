#pragma once
// The stereo calibration as OpenCV FileStorage YAML, with the names cv::stereoCalibrate users
// know (K1, D1, K2, D2, R, T, E, F, R1, R2, P1, P2, Q), the image size, the RMS and the per-view
// errors. Reading checks every field and names the file, the field and the problem.

#include "core/calibration/StereoCalibrator.h"
#include "core/common/Status.h"

#include <string>

namespace vgr::calib {

// Written to a temporary file beside `path`, then renamed over it.
Status writeStereoCalibration(const StereoCalibration& calibration, const std::string& path);
Result<StereoCalibration> readStereoCalibration(const std::string& path);

}  // namespace vgr::calib
