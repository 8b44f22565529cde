#pragma once
// The camera mount (flange -> left camera) as OpenCV FileStorage YAML: `camera_in_flange`, a 4x4
// homogeneous matrix in mm, with how it was found (method, residuals, every method's figures).
// Reading checks the matrix and names the file, the field and the problem.

#include "core/calibration/HandEyeCalibrator.h"
#include "core/common/Status.h"
#include "core/geometry/Pose.h"

#include <string>

namespace vgr::calib {

Status writeHandEyeCalibration(const HandEyeResult& result, std::size_t sampleCount,
                               const std::string& path);
Result<Pose> readCameraMount(const std::string& path);
// The same from the file's text (what the fuzzer feeds); `sourceName` names it in messages.
Result<Pose> parseCameraMount(const std::string& text, const std::string& sourceName);

}  // namespace vgr::calib
