#include "core/stereo/StereoPipeline.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

namespace vgr::stereo {

namespace {

using Clock = std::chrono::steady_clock;

// The automatic coarse scale (FocusedStereoSettings::fullFrameScale 0).
constexpr int kCoarseMinColumns = 160;
constexpr int kCoarseMaxScale = 4;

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
    // [X Y Z W] = Q [u + ox, v + oy, d, 1], in float and only where matched: the same as
    // cv::reprojectImageTo3D, which transforms every pixel and took 7-8 ms of a 640x480 step.
    CV_Assert(disparityPx.type() == CV_32F && valid.type() == CV_8U && q.size() == cv::Size(4, 4));
    cv::Matx44d qd;
    q.convertTo(cv::Mat(4, 4, CV_64F, qd.val), CV_64F);
    const cv::Matx44f Q = qd;
    cloud.create(disparityPx.size(), CV_32FC3);
    for (int v = 0; v < disparityPx.rows; ++v) {
        const float* d = disparityPx.ptr<float>(v);
        const std::uint8_t* ok = valid.ptr<std::uint8_t>(v);
        cv::Vec3f* out = cloud.ptr<cv::Vec3f>(v);
        const float y = static_cast<float>(v + offset.y);
        // The row's part of Q [u, v, d, 1]: Q's columns 1 and 3.
        const cv::Vec4f row(Q(0, 1) * y + Q(0, 3), Q(1, 1) * y + Q(1, 3), Q(2, 1) * y + Q(2, 3),
                            Q(3, 1) * y + Q(3, 3));
        for (int u = 0; u < disparityPx.cols; ++u) {
            out[u] = cv::Vec3f(0.0f, 0.0f, 0.0f);
            if (!ok[u]) continue;
            const float x = static_cast<float>(u + offset.x);
            const float w = Q(3, 0) * x + Q(3, 2) * d[u] + row[3];
            if (!(std::abs(w) > 1e-12f)) continue;
            const float inv = 1.0f / w;
            out[u] = cv::Vec3f((Q(0, 0) * x + Q(0, 2) * d[u] + row[0]) * inv,
                               (Q(1, 0) * x + Q(1, 2) * d[u] + row[1]) * inv,
                               (Q(2, 0) * x + Q(2, 2) * d[u] + row[2]) * inv);
        }
    }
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
    // crop starts that far left of the region (and a margin of context around it). Where the
    // image allows, the right crop starts minD columns left of the left one instead: the band
    // is then searched from 0 and the crop needs only numD columns of lead, not minD + numD
    // (at minD 96 and a 32 px band, a crop a third narrower).
    const int leadFromZero = region.x - numD - marginPx;
    const int rightShift = leadFromZero >= minD ? minD : 0;
    const int searchFrom = minD - rightShift;
    const int left = std::max(0, region.x - (searchFrom + numD) - marginPx);
    const int top = std::max(0, region.y - marginPx);
    const int right = std::min(image.width, region.br().x + marginPx);
    const int bottom = std::min(image.height, region.br().y + marginPx);
    const cv::Rect crop(left, top, right - left, bottom - top);
    const cv::Rect rightCrop(left - rightShift, top, crop.width, crop.height);
    matcher_.computeFixedPoint(rectified.left(crop), rectified.right(rightCrop), disparity16_,
                               searchFrom, numD);
    fixedPointToPixels(disparity16_, searchFrom, regionDisparity_, regionValid_);
    if (rightShift > 0)  // back to the full image's disparity, where matched
        cv::add(regionDisparity_, cv::Scalar(rightShift), regionDisparity_, regionValid_);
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
    // The coarse match blurs depth edges: near the target's outline it sees the background over
    // target pixels, which the full-quality match has right. The veto is kept back from where
    // the coarse match saw the band by about that blur; kept farther, the target's match grows
    // into a textured background around it. Measured: at 1/2, one coarse pixel (the
    // synthetic pair of test_stereo_matching 0 % bad in the region; test_stereo_camera_focus's
    // pairs 0.9 % of the target's pixels bad, 1.7 % in the full frame's match, 3.0 % with no
    // margin). At 1/4 the blur spans 2.5 coarse pixels (its 5 px block spans 20 px): 10 px
    // gives 1.0 % on test_stereo_camera_focus (8 px: 1.7 %, 4 px: 4.7 %).
    const int radius = coarseScale <= 2 ? coarseScale : 2 * coarseScale + 2;
    if (coarseScale > 1)
        cv::erode(
            outsideBand, outsideBand,
            cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * radius + 1, 2 * radius + 1)));
    regionValid_(inside).setTo(0, outsideBand);
    // The coarse match also blurs the target's edge over the background beside it, up to one of
    // its pixels wide. There, where the full-quality search of the band found nothing, the
    // coarse value in the band goes (it had moved the target's outline, and its centre, by up to
    // 4 px at 1/4). A hole inside the target, farther from the coarse edge, keeps it.
    const cv::Mat coarseInBand = (coarseD >= static_cast<float>(focus.minDisparity) - slack) &
                                 (coarseD <= static_cast<float>(focus.maxDisparity) + slack) &
                                 coarseValid;
    cv::Mat nearCoarseEdge;
    cv::dilate(~coarseInBand, nearCoarseEdge,
               cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * radius + 1, 2 * radius + 1)));
    const cv::Mat blurredEdge = coarseInBand & nearCoarseEdge & ~regionValid_(inside);
    out.valid(region).setTo(0, blurredEdge);
    out.disparity(region).setTo(0.0f, blurredEdge);
    regionDisparity_(inside).copyTo(out.disparity(region), regionValid_(inside));
    out.valid(region) |= regionValid_(inside);
    return region;
}

Status StereoPipeline::processFocused(const cv::Mat& left, const cv::Mat& right,
                                      const StereoFocus& focus,
                                      const FocusedStereoSettings& focused, StereoResult& out) {
    if (Status s = checkPair(left, right); !s) return s;
    if (focused.fullFrameScale < 0 || focused.fullFrameScale > 8)
        return Status::failure("fullFrameScale: must be in [0, 8] (got " +
                               std::to_string(focused.fullFrameScale) + ")");
    const int scale = focused.fullFrameScale > 0
                          ? focused.fullFrameScale
                          : std::clamp(left.cols / kCoarseMinColumns, 1, kCoarseMaxScale);
    auto t0 = Clock::now();
    rectification_.rectify(left, right, out.left, out.right);
    out.timing.remapMs = msSince(t0);
    t0 = Clock::now();
    matchCoarse(out, scale, out);
    out.fullFrameScale = scale;
    out.matchedRegion = matchRegion(out, focus, focused.marginPx, scale, out);
    dropUntexturedMatches(out.left, settings(), out.disparity, out.valid);
    out.timing.matchMs = msSince(t0);
    t0 = Clock::now();
    reprojectToCloud(out.disparity, out.valid, rectification_.q(), cv::Point(0, 0), out.cloud);
    out.timing.reprojectMs = msSince(t0);
    return Status::success();
}

}  // namespace vgr::stereo
