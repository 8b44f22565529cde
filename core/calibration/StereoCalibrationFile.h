#pragma once
// The stereo calibration as OpenCV FileStorage YAML, with the names cv::stereoCalibrate users
// know (K1, D1, K2, D2, R, T, E, F, R1, R2, P1, P2, Q), the image size, the RMS and the per-view
// errors. Reading checks every field and names the file, the field and the problem.

#include "core/calibration/StereoCalibrator.h"
#include "core/common/Status.h"

#include <functional>
#include <string>

namespace cv {
class FileNode;
class FileStorage;
}  // namespace cv

namespace vgr::calib {

// Writes an OpenCV FileStorage YAML file atomically (core/common/AtomicFile.h): a reader sees
// the old file or the new one, never half of one, and a failed write says so and leaves the old
// file. The calibration files all go through it.
Status writeYamlAtomically(const std::string& path,
                           const std::function<void(cv::FileStorage&)>& write);
// What is wrong with `node` as an OpenCV matrix (!!opencv-matrix), checked before OpenCV
// allocates it from its header: rows and cols integers with at most `maxElements` elements, a
// known dt, and as many data values as they say. Empty when it is fine.
std::string opencvMatrixProblem(const cv::FileNode& node, int maxElements);
Status writeStereoCalibration(const StereoCalibration& calibration, const std::string& path);
Result<StereoCalibration> readStereoCalibration(const std::string& path);
// The same from the file's text (what the fuzzer feeds); `sourceName` names it in messages.
Result<StereoCalibration> parseStereoCalibration(const std::string& text,
                                                 const std::string& sourceName);

}  // namespace vgr::calib
