#pragma once
// The stereo calibration as OpenCV FileStorage YAML, with the names cv::stereoCalibrate users
// know (K1, D1, K2, D2, R, T, E, F, R1, R2, P1, P2, Q), the image size, the RMS and the per-view
// errors. Reading checks every field and names the file, the field and the problem.

#include "core/calibration/StereoCalibrator.h"
#include "core/common/Status.h"

#include <functional>
#include <string>

namespace cv {
class FileStorage;
}

namespace vgr::calib {

// Written to a temporary file beside `path`, then renamed over it.
// Writes an OpenCV FileStorage YAML file through a temporary file and a rename: a reader sees
// the old file or the new one, never half of one. The calibration files all go through it.
Status writeYamlAtomically(const std::string& path,
                           const std::function<void(cv::FileStorage&)>& write);
Status writeStereoCalibration(const StereoCalibration& calibration, const std::string& path);
Result<StereoCalibration> readStereoCalibration(const std::string& path);

}  // namespace vgr::calib
