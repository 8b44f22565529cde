#pragma once
// Organized point clouds as PCD files (binary, FIELDS x y z, float), the format PCL and
// CloudCompare read. Points are written exactly as the camera delivered them, so a replayed
// recording is the same input the tracker saw live.

#include "core/common/Status.h"

#include <opencv2/core/mat.hpp>

#include <istream>
#include <string>

namespace vgr {

// `cloud` is CV_32FC3, width x height.
Status writeOrganizedPcd(const std::string& path, const cv::Mat& cloud);
// Reads an organized PCD into CV_32FC3: x, y and z from any field layout PCL writes (any
// order, type and COUNT; ascii, binary or binary_compressed), other fields skipped.
Result<cv::Mat> readOrganizedPcd(const std::string& path);
// The same from a stream (seekable: its size bounds what the header may claim); `path` names
// the source in messages.
Result<cv::Mat> readOrganizedPcd(std::istream& in, const std::string& path);

}  // namespace vgr
