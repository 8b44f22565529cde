#pragma once
// A square's yaw, which its second moments cannot give (they are the same at every turn of a
// square): from the minimum-area rectangle around its outline (cv::minAreaRect), whose sides are
// the square's, modulo 90 degrees. How much of that rectangle the outline fills tells a square
// (0.95 to 0.99) from a disc (pi/4 = 0.785), whose rectangle has any turn.
//
// Measured against the fourth harmonic of the outline's edge directions (atan2(sum sin 4t,
// sum cos 4t) / 4 over the smoothed mask's gradients) on rendered squares: the rectangle's sides
// are within 0.2 deg of the truth on whole squares of 167 px a side (0.04 to 0.07 deg RMS, with
// ragged outlines too; 0.13 to 0.36 deg at 46 px), where the harmonic came to 0.03 to 0.16 deg
// RMS only with a 2 px smoothing; with a corner cut off by an occluder (up to half the diagonal
// in), the rectangle stays within 0.15 deg, while the cut's own edge pulls the harmonic off by
// up to 3 to 6 deg. The rectangle is the hull's: a cut only takes area away inside it.

#include "core/perception/BlobAnalyzer.h"

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <optional>
#include <vector>

namespace vgr {

struct SquareOutlineMeasurement {
    double sideDirectionRad = 0.0;  // of one side, from +x toward +y, in (-pi/4, pi/4]
    // The outline's area over its minimum-area rectangle's: near 1 for a square or a rectangle,
    // pi/4 for a disc.
    double rectangleFill = 0.0;
};

class SquareOutline {
  public:
    // The outer outline of `blob` in `labels` (CV_32S, BlobAnalyzer::labels(): filled holes
    // carry the blob's label). Nullopt for a blob too small to have sides (a rectangle side
    // under kMinSidePx). Buffers are kept between calls.
    std::optional<SquareOutlineMeasurement> measure(const cv::Mat& labels, const Blob& blob);

    static constexpr double kMinSidePx = 8.0;

  private:
    cv::Mat mask_;
    std::vector<std::vector<cv::Point>> contours_;
};

}  // namespace vgr
