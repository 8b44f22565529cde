#pragma once
// The stereo step of a stereo camera, from a raw image pair to the organized cloud the
// perception reads: remap (the rectification, computed once) -> matcher -> disparity ->
// reprojection through Q to points in mm in the rectified left camera frame, unmatched points
// (0, 0, 0). Not thread safe: one pipeline per capturing thread (it keeps its buffers).

#include "core/camera/Frame.h"
#include "core/common/Status.h"
#include "core/stereo/DisparityMatcher.h"
#include "core/stereo/StereoRectification.h"

#include <opencv2/core/mat.hpp>

#include <memory>

namespace vgr::stereo {

struct StereoTiming {
    double remapMs = 0.0;
    double matchMs = 0.0;
    double reprojectMs = 0.0;
    double totalMs() const { return remapMs + matchMs + reprojectMs; }
};

// Where the tracker expects its target in the next frame: a region of the rectified left
// image and the target's disparity band. Matched at full quality; the rest of the frame at a
// lower resolution (for re-acquisition and the operator's view).
struct StereoFocus {
    cv::Rect region;
    int minDisparity = 0;  // the band searched inside the region, px
    int maxDisparity = 0;
};

struct FocusedStereoSettings {
    // The full frame is matched at 1 / fullFrameScale of the resolution (and of the disparity
    // range); 1 matches it at full resolution. 0: the coarsest of 1/1 to 1/4 that keeps 160
    // columns (1/4 at 640x480: about 3 ms with 128 disparities, 11 ms at 1/2, and every plate
    // still found for re-acquisition and the twins' gating; 1/2 at 320x240). The target's
    // region is matched at full quality either way.
    int fullFrameScale = 0;
    // Context around the region, px: SGBM's paths need some to agree with a full-frame match.
    int marginPx = 16;
};

struct StereoResult {
    cv::Mat left, right;  // rectified, CV_8UC1
    cv::Mat disparity;    // CV_32F, pixels; 0 where unmatched
    cv::Mat valid;        // CV_8U, 255 where matched
    cv::Mat cloud;        // CV_32FC3, mm, rectified left camera frame; (0,0,0) where unmatched
    StereoTiming timing;
    cv::Rect matchedRegion;  // the focus region matched at full quality (empty: none)
    int fullFrameScale = 1;  // the full frame was matched at 1 / this of the resolution
};

// Points of a disparity map through Q (`offset`: the map's top-left pixel in the full image),
// invalid = (0,0,0). `cloud` is CV_32FC3 of the disparity's size.
void reprojectToCloud(const cv::Mat& disparityPx, const cv::Mat& valid, const cv::Mat& q,
                      cv::Point offset, cv::Mat& cloud);

class StereoPipeline {
  public:
    // The settings are checked (validate()); the message names the field at fault.
    static Result<std::unique_ptr<StereoPipeline>> create(StereoRectification rectification,
                                                          const StereoMatcherSettings& settings);

    const StereoRectification& rectification() const { return rectification_; }
    const StereoMatcherSettings& settings() const { return matcher_.settings(); }
    // Other settings from the next pair on (the matcher is made again); checked first, the
    // message names the field at fault and the settings in use stay.
    Status setMatcherSettings(const StereoMatcherSettings& settings);
    // The rectified left camera, as the driver reports it.
    const Intrinsics& intrinsics() const { return rectification_.rectifiedIntrinsics(); }

    // The whole frame at full resolution. Images must be CV_8UC1 of the calibration's size;
    // the message says what they are instead.
    Status process(const cv::Mat& left, const cv::Mat& right, StereoResult& out);

    // The focus region at full quality, inside it the pixels of its band; elsewhere (and where
    // the region found nothing in its band) the full frame at a lower resolution.
    Status processFocused(const cv::Mat& left, const cv::Mat& right, const StereoFocus& focus,
                          const FocusedStereoSettings& focused, StereoResult& out);

    // Checks a pair before it is processed: "left image is 800x600 CV_8UC3, expected 640x480
    // CV_8UC1".
    Status checkPair(const cv::Mat& left, const cv::Mat& right) const;

  private:
    StereoPipeline(StereoRectification rectification, const StereoMatcherSettings& settings)
        : rectification_(std::move(rectification)), matcher_(settings) {}

    StereoRectification rectification_;
    // Matches the full frame at 1 / scale into out.disparity / out.valid at full size.
    void matchCoarse(const StereoResult& rectified, int scale, StereoResult& out);
    // Matches `focus` into out.disparity / out.valid where it finds its band (and the coarse
    // match at 1 / coarseScale, already in `out`, did not see a surface outside it); returns
    // the region matched.
    cv::Rect matchRegion(const StereoResult& rectified, const StereoFocus& focus, int marginPx,
                         int coarseScale, StereoResult& out);

    DisparityMatcher matcher_;
    cv::Mat disparity16_;
    cv::Mat smallLeft_, smallRight_, smallDisparity_, smallValid_, regionDisparity_, regionValid_;
};

}  // namespace vgr::stereo
