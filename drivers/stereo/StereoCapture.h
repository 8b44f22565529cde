#pragma once
// The images of a stereo source, through OpenCV's capture: two V4L2 devices (both grabbed
// before either is decoded, so the pair is taken as close together as the devices allow), one
// side-by-side device (cut into its left and right halves), or two image sequences or videos.
// Owned by one thread: the driver's worker.

#include "core/common/Status.h"
#include "drivers/stereo/StereoCameraSettings.h"

#include <opencv2/videoio.hpp>

#include <memory>

namespace vgr::stereo {

class StereoCapture {
  public:
    // Opens the source and asks it for the settings' size and rate. A device that is missing
    // or busy, or a pattern that matches no file, is refused saying which.
    static Result<std::unique_ptr<StereoCapture>> open(const StereoCameraSettings& settings);

    enum class Grab { Pair, EndOfFiles, Failed };
    // One pair, grey (CV_8UC1). Failed: `problem` says what (no frame, wrong size, ...).
    Grab grab(cv::Mat& left, cv::Mat& right, std::string& problem);

    // Starts a file source again from its first pair (false for a device, or if it failed).
    bool rewind();

  private:
    explicit StereoCapture(StereoCameraSettings settings) : settings_(std::move(settings)) {}
    Status openAll();
    bool checkSize(const cv::Mat& image, const char* which, std::string& problem) const;

    StereoCameraSettings settings_;
    cv::VideoCapture left_, right_;
    cv::Mat rawLeft_, rawRight_;
};

}  // namespace vgr::stereo
