#pragma once
// Finds a tracked target that depth cannot see, in the left image alone: where the left image
// has no stereo partner (the border band as wide as the disparity) or the matcher left a hole.
// The target's appearance is kept from its last clean view, as a square from the middle of its
// top face in its own axes; a search is that square matched (normalized cross-correlation)
// around the predicted pixel, in the image turned by the yaw the target has turned since and
// scaled by its change of depth. Identical twins look the same, so only the prediction's gate
// tells them apart: the search never reaches further than the caller's radius.

#include "core/camera/Frame.h"

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <optional>

namespace vgr {

struct ImageMatch {
    cv::Point2d centrePx;  // the target's centre in the left image
    double score = 0.0;    // normalized cross-correlation, -1..1
};

class ImageReacquirer {
  public:
    // Keeps the appearance: `centrePx` and `yawRad` (image angle of the major axis), the face's
    // shorter side `minorPx` in pixels, at `depthMm`.
    void remember(const cv::Mat& leftGray, cv::Point2d centrePx, double yawRad, double minorPx,
                  double depthMm);
    void forget() { template_.release(); }
    bool hasAppearance() const { return !template_.empty(); }

    // The best match within `radiusPx` of `predictedPx`, for a target now at `yawRad` and
    // `depthMm`; absent when nothing scores `minScore` or more.
    std::optional<ImageMatch> find(const cv::Mat& leftGray, cv::Point2d predictedPx, double yawRad,
                                   double depthMm, double radiusPx, double minScore) const;

  private:
    // CV_8UC1, square, in the target's axes; one of its pixels spans pixelPx_ image pixels at
    // the remembered depth (the face is sampled down to a small square: the search then costs
    // the same at any resolution).
    cv::Mat template_;
    double pixelPx_ = 1.0;
    double depthMm_ = 0.0;
    mutable cv::Mat region_, search_, scores_;
    std::optional<ImageMatch> findTurned(const cv::Mat& leftGray, cv::Point2d predictedPx,
                                         double yawRad, double scale, double radiusPx) const;
};

}  // namespace vgr
