#include "core/stereo/StereoPipeline.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>

namespace vgr::stereo {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string describeImage(const cv::Mat& m) {
    if (m.empty()) return "empty";
    return std::to_string(m.cols) + "x" + std::to_string(m.rows) + " " +
           (m.type() == CV_8UC1   ? "CV_8UC1"
            : m.type() == CV_8UC3 ? "CV_8UC3"
                                  : "of type " + std::to_string(m.type()));
}

}  // namespace

void reprojectToCloud(const cv::Mat& disparityPx, const cv::Mat& valid, const cv::Mat& q,
                      cv::Point offset, cv::Mat& cloud) {
    // Q applied to the pixel (u + ox, v + oy): the offset folds into Q's translation columns.
    cv::Mat shift = cv::Mat::eye(4, 4, CV_64F);
    shift.at<double>(0, 3) = offset.x;
    shift.at<double>(1, 3) = offset.y;
    const cv::Mat qShifted = q * shift;
    cv::reprojectImageTo3D(disparityPx, cloud, qShifted, false, CV_32F);
    cloud.setTo(cv::Scalar::all(0.0), ~valid);
}

Result<std::unique_ptr<StereoPipeline>> StereoPipeline::create(
    StereoRectification rectification, const StereoMatcherSettings& settings) {
    using R = Result<std::unique_ptr<StereoPipeline>>;
    if (Status s = validate(settings); !s) return R::failure("stereo matcher: " + s.message());
    return std::unique_ptr<StereoPipeline>(new StereoPipeline(std::move(rectification), settings));
}

Status StereoPipeline::setMatcherSettings(const StereoMatcherSettings& settings) {
    if (Status s = validate(settings); !s) return Status::failure("stereo matcher: " + s.message());
    if (settings != matcher_.settings()) matcher_ = DisparityMatcher(settings);
    return Status::success();
}

Status StereoPipeline::checkPair(const cv::Mat& left, const cv::Mat& right) const {
    const cv::Size size = rectification_.imageSize();
    const std::string expected =
        std::to_string(size.width) + "x" + std::to_string(size.height) + " CV_8UC1";
    if (left.size() != size || left.type() != CV_8UC1)
        return Status::failure("left image is " + describeImage(left) + ", expected " + expected);
    if (right.size() != size || right.type() != CV_8UC1)
        return Status::failure("right image is " + describeImage(right) + ", expected " + expected);
    return Status::success();
}

Status StereoPipeline::process(const cv::Mat& left, const cv::Mat& right, StereoResult& out) {
    if (Status s = checkPair(left, right); !s) return s;
    auto t0 = Clock::now();
    rectification_.rectify(left, right, out.left, out.right);
    out.timing.remapMs = msSince(t0);
    t0 = Clock::now();
    matchCoarse(out, 1, out);
    out.matchedRegion = cv::Rect();
    out.fullFrameScale = 1;
    dropUntexturedMatches(out.left, settings(), out.disparity, out.valid);
    out.timing.matchMs = msSince(t0);
    t0 = Clock::now();
    reprojectToCloud(out.disparity, out.valid, rectification_.q(), cv::Point(0, 0), out.cloud);
    out.timing.reprojectMs = msSince(t0);
    return Status::success();
}

void StereoPipeline::matchCoarse(const StereoResult& rectified, int scale, StereoResult& out) {
    const StereoMatcherSettings& s = settings();
    if (scale <= 1) {
        matcher_.computeFixedPoint(rectified.left, rectified.right, disparity16_);
        fixedPointToPixels(disparity16_, s.minDisparity, out.disparity, out.valid);
        return;
    }
    const cv::Size small(rectified.left.cols / scale, rectified.left.rows / scale);
    cv::resize(rectified.left, smallLeft_, small, 0, 0, cv::INTER_AREA);
    cv::resize(rectified.right, smallRight_, small, 0, 0, cv::INTER_AREA);
    // The same depths at 1 / scale: the band shrinks with the image.
    const int minD = s.minDisparity / scale;
    const int numD = std::max(16, (s.numDisparities / scale + 15) / 16 * 16);
    matcher_.computeFixedPoint(smallLeft_, smallRight_, disparity16_, minD, numD);
    fixedPointToPixels(disparity16_, minD, smallDisparity_, smallValid_);
    smallDisparity_ *= static_cast<float>(scale);
    cv::resize(smallDisparity_, out.disparity, rectified.left.size(), 0, 0, cv::INTER_NEAREST);
    cv::resize(smallValid_, out.valid, rectified.left.size(), 0, 0, cv::INTER_NEAREST);
}

cv::Rect StereoPipeline::matchRegion(const StereoResult& rectified, const StereoFocus& focus,
                                     int marginPx, int coarseScale, StereoResult& out) {
    const cv::Rect image(0, 0, rectified.left.cols, rectified.left.rows);
    const cv::Rect region = focus.region & image;
    if (region.empty() || focus.maxDisparity < focus.minDisparity) return {};
    // A pixel to spare on each side of the band (matches on the search's edges are dropped).
    const int minD = std::max(focus.minDisparity - 1, 0);
    const int numD = std::max(16, (focus.maxDisparity + 2 - minD + 15) / 16 * 16);
    // The matcher leaves the leftmost minD + numD columns of what it is given unmatched: the
    // crop starts that far left of the region (and a margin of context around it).
    const int left = std::max(0, region.x - (minD + numD) - marginPx);
    const int top = std::max(0, region.y - marginPx);
    const int right = std::min(image.width, region.br().x + marginPx);
    const int bottom = std::min(image.height, region.br().y + marginPx);
    const cv::Rect crop(left, top, right - left, bottom - top);
    matcher_.computeFixedPoint(rectified.left(crop), rectified.right(crop), disparity16_, minD,
                               numD);
    fixedPointToPixels(disparity16_, minD, regionDisparity_, regionValid_);
    // A surface outside the band still gets the best match inside it, which then lies on the
    // band's edge: such matches are dropped (the band is searched with a pixel to spare).
    regionValid_.setTo(0, regionDisparity_ < static_cast<float>(minD) + 1.0f);
    regionValid_.setTo(0, regionDisparity_ > static_cast<float>(minD + numD) - 2.0f);
    const cv::Rect inside(region.x - crop.x, region.y - crop.y, region.width, region.height);
    // A surface far outside the band (the background around the target) still finds a best
    // match inside it: where the coarse match saw such a surface, the coarse value stays.
    const cv::Mat coarseD = out.disparity(region), coarseValid = out.valid(region);
    const float slack = 2.0f * static_cast<float>(coarseScale);
    cv::Mat outsideBand = ((coarseD < static_cast<float>(focus.minDisparity) - slack) |
                           (coarseD > static_cast<float>(focus.maxDisparity) + slack)) &
                          coarseValid;
    // The coarse match blurs depth edges by about one of its pixels: near the target's outline
    // it sees the background over target pixels, which the full-quality match has right. The
    // veto is kept that far from where the coarse match saw the band (on test_stereo_camera_
    // focus's pairs 0.9 % of the target's pixels bad with it, 3.0 % without, 1.7 % in the full
    // frame's match; kept farther, the target's match grows into the background around it).
    const int radius = coarseScale;
    if (coarseScale > 1)
        cv::erode(
            outsideBand, outsideBand,
            cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * radius + 1, 2 * radius + 1)));
    regionValid_(inside).setTo(0, outsideBand);
    // Where the band found nothing (the background behind the target), the coarse match stays.
    regionDisparity_(inside).copyTo(out.disparity(region), regionValid_(inside));
    out.valid(region) |= regionValid_(inside);
    return region;
}

Status StereoPipeline::processFocused(const cv::Mat& left, const cv::Mat& right,
                                      const StereoFocus& focus,
                                      const FocusedStereoSettings& focused, StereoResult& out) {
    if (Status s = checkPair(left, right); !s) return s;
    if (focused.fullFrameScale < 1 || focused.fullFrameScale > 8)
        return Status::failure("fullFrameScale: must be in [1, 8] (got " +
                               std::to_string(focused.fullFrameScale) + ")");
    auto t0 = Clock::now();
    rectification_.rectify(left, right, out.left, out.right);
    out.timing.remapMs = msSince(t0);
    t0 = Clock::now();
    matchCoarse(out, focused.fullFrameScale, out);
    out.fullFrameScale = focused.fullFrameScale;
    out.matchedRegion = matchRegion(out, focus, focused.marginPx, focused.fullFrameScale, out);
    dropUntexturedMatches(out.left, settings(), out.disparity, out.valid);
    out.timing.matchMs = msSince(t0);
    t0 = Clock::now();
    reprojectToCloud(out.disparity, out.valid, rectification_.q(), cv::Point(0, 0), out.cloud);
    out.timing.reprojectMs = msSince(t0);
    return Status::success();
}

}  // namespace vgr::stereo
