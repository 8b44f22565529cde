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
// What is wrong with `text` as a calibration file, checked before OpenCV parses it: at most
// 1 MiB, no NUL byte, at most 4096 '[', '{' and '<' (each may open a nesting level, and
// OpenCV's parsers recurse per level), and a YAML file (one that starts with %YAML) one
// document whose top level is a map starting at the first column, with no line over 4096
// characters. OpenCV 4.6's YAML parser loops forever on some texts where a second document
// follows the first (a '...' line, or a top level that starts indented and ends before the file
// does, then a line starting with '-'); this refuses every such text, which no calibration file
// is. Empty when it is fine.
std::string opencvTextProblem(const std::string& text);
// A calibration file's text, read whole (at most 1 MiB), for the parse functions below.
Result<std::string> readCalibrationText(const std::string& path);
Status writeStereoCalibration(const StereoCalibration& calibration, const std::string& path);
Result<StereoCalibration> readStereoCalibration(const std::string& path);
// The same from the file's text (what the fuzzer feeds); `sourceName` names it in messages.
Result<StereoCalibration> parseStereoCalibration(const std::string& text,
                                                 const std::string& sourceName);

}  // namespace vgr::calib
