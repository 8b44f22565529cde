#include "tests/bench/ContribStereoSteps.h"

#include "core/stereo/DisparityMatcher.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/stereo.hpp>
#include <opencv2/ximgproc/disparity_filter.hpp>

#include <chrono>
#include <memory>

namespace vgr::bench {

namespace {

using namespace vgr::stereo;
using Clock = std::chrono::steady_clock;

// StereoBinaryBM writes disparity x this factor into 8 bits, truncated and wrapping above 255:
// 2 is the finest step (0.5 px) that still holds 128 disparities.
constexpr int kBinaryBmScale = 2;

double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Rectified pair -> disparity in pixels (CV_32F, 0 where unmatched) and validity (CV_8U).
using MatchToPixels = std::function<void(const cv::Mat& left, const cv::Mat& right,
                                         cv::Mat& disparityPx, cv::Mat& valid)>;

// The pipeline's step around a matcher, timed the same way: remap, match (with the texture
// filter the pipeline gives the SGBM modes), reprojection of matched pixels.
StereoStep timedStep(const StereoRectification& rectification,
                     const StereoMatcherSettings& settings, MatchToPixels match) {
    return [rectification, settings, match](const cv::Mat& left, const cv::Mat& right,
                                            StereoResult& out) {
        auto t0 = Clock::now();
        rectification.rectify(left, right, out.left, out.right);
        out.timing.remapMs = msSince(t0);
        t0 = Clock::now();
        match(out.left, out.right, out.disparity, out.valid);
        dropUntexturedMatches(out.left, settings, out.disparity, out.valid);
        out.timing.matchMs = msSince(t0);
        t0 = Clock::now();
        reprojectToCloud(out.disparity, out.valid, rectification.q(), cv::Point(0, 0), out.cloud);
        out.timing.reprojectMs = msSince(t0);
        out.matchedRegion = cv::Rect();
        out.fullFrameScale = 1;
    };
}

// The stereo module's matchers search disparities 0..numDisparities-1 whatever minDisparity
// says (StereoBinarySGBM adds minDisparity to what it found; StereoBinaryBM ignores it). The
// band minDisparity.. is searched by matching the left image from column minDisparity against
// the right one up to minDisparity columns before its end, and adding minDisparity back: the
// columns left of minDisparity have no partner in the band anyway. The module indexes the
// images' rows as contiguous, so the crops are copied.
struct ShiftedPair {
    cv::Mat left, right;
    void cut(const cv::Mat& l, const cv::Mat& r, int minDisparity) {
        l.colRange(minDisparity, l.cols).copyTo(left);
        r.colRange(0, r.cols - minDisparity).copyTo(right);
    }
};

// A crop's disparity (px, search from 0) into the full frame's, minDisparity added back.
void placeShifted(const cv::Mat& cropPx, const cv::Mat& cropValid, cv::Size frame, int minDisparity,
                  cv::Mat& disparityPx, cv::Mat& valid) {
    disparityPx.create(frame, CV_32F);
    disparityPx.setTo(0.0f);
    valid.create(frame, CV_8U);
    valid.setTo(0);
    cv::Mat px = disparityPx.colRange(minDisparity, frame.width);
    cv::add(cropPx, cv::Scalar(minDisparity), px, cropValid);
    cropValid.copyTo(valid.colRange(minDisparity, frame.width));
}

}  // namespace

StereoStep wlsFilteredSgbmStep(const StereoRectification& rectification,
                               const StereoMatcherSettings& s, const WlsOptions& options) {
    struct State {
        cv::Ptr<cv::StereoSGBM> left;
        cv::Ptr<cv::StereoMatcher> right;
        cv::Ptr<cv::ximgproc::DisparityWLSFilter> filter;
        cv::Mat leftDisparity16, rightDisparity16, filtered16;
    };
    auto state = std::make_shared<State>();
    state->left = createSgbm(s);
    // In this order, as ximgproc's sample: the filter adjusts the left matcher, and the right
    // matcher copies the adjusted one.
    state->filter = cv::ximgproc::createDisparityWLSFilter(state->left);
    state->right = cv::ximgproc::createRightMatcher(state->left);
    state->filter->setLambda(options.lambda);
    state->filter->setSigmaColor(options.sigmaColor);
    const int minDisparity = s.minDisparity;
    const float minConfidence = options.minConfidence;
    return timedStep(rectification, s,
                     [state, minDisparity, minConfidence](const cv::Mat& left, const cv::Mat& right,
                                                          cv::Mat& disparityPx, cv::Mat& valid) {
                         state->left->compute(left, right, state->leftDisparity16);
                         state->right->compute(right, left, state->rightDisparity16);
                         state->filter->filter(state->leftDisparity16, left, state->filtered16,
                                               state->rightDisparity16);
                         // The filtered map is OpenCV's fixed point again, -16 outside the
                         // filter's region (the leftmost minDisparity + numDisparities columns).
                         fixedPointToPixels(state->filtered16, minDisparity, disparityPx, valid);
                         if (minConfidence > 0.0f) {
                             const cv::Mat trusted =
                                 state->filter->getConfidenceMap() >= minConfidence;
                             valid &= trusted;
                             disparityPx.setTo(0.0f, ~valid);
                         }
                     });
}

StereoStep binarySgbmStep(const StereoRectification& rectification,
                          const StereoMatcherSettings& s) {
    struct State {
        cv::Ptr<cv::stereo::StereoBinarySGBM> matcher;
        ShiftedPair pair;
        cv::Mat disparity16, cropPx, cropValid;
    };
    auto state = std::make_shared<State>();
    state->matcher = cv::stereo::StereoBinarySGBM::create(
        0, s.numDisparities, s.blockSize, s.effectiveP1(), s.effectiveP2(), s.disp12MaxDiff,
        s.preFilterCap, s.uniquenessRatio, s.speckleWindowSize, s.speckleRange,
        cv::stereo::StereoBinarySGBM::MODE_SGBM);
    // OpenCV's filterSpeckles, as StereoSGBM uses, rather than the module's hole averaging.
    state->matcher->setSpekleRemovalTechnique(cv::stereo::CV_SPECKLE_REMOVAL_ALGORITHM);
    const int minDisparity = s.minDisparity;
    return timedStep(rectification, s,
                     [state, minDisparity](const cv::Mat& left, const cv::Mat& right,
                                           cv::Mat& disparityPx, cv::Mat& valid) {
                         state->pair.cut(left, right, minDisparity);
                         state->matcher->compute(state->pair.left, state->pair.right,
                                                 state->disparity16);
                         // x 16 in CV_16S, -16 where unmatched, as StereoSGBM at minDisparity 0.
                         fixedPointToPixels(state->disparity16, 0, state->cropPx, state->cropValid);
                         placeShifted(state->cropPx, state->cropValid, left.size(), minDisparity,
                                      disparityPx, valid);
                     });
}

StereoStep binaryBmStep(const StereoRectification& rectification, const StereoMatcherSettings& s,
                        int aggregationWindow) {
    struct State {
        cv::Ptr<cv::stereo::StereoBinaryBM> matcher;
        ShiftedPair pair;
        cv::Mat disparity8, cropPx, cropValid;
    };
    auto state = std::make_shared<State>();
    state->matcher = cv::stereo::StereoBinaryBM::create(s.numDisparities, s.blockSize);
    state->matcher->setMinDisparity(0);
    state->matcher->setPreFilterCap(s.preFilterCap);
    state->matcher->setTextureThreshold(s.textureThreshold);
    state->matcher->setUniquenessRatio(s.uniquenessRatio);
    state->matcher->setSpeckleWindowSize(s.speckleWindowSize);
    state->matcher->setSpeckleRange(s.speckleRange);
    state->matcher->setDisp12MaxDiff(s.disp12MaxDiff);
    state->matcher->setScalleFactor(kBinaryBmScale);
    state->matcher->setAgregationWindowSize(aggregationWindow);
    state->matcher->setUsePrefilter(false);
    const int minDisparity = s.minDisparity;
    return timedStep(rectification, s,
                     [state, minDisparity](const cv::Mat& left, const cv::Mat& right,
                                           cv::Mat& disparityPx, cv::Mat& valid) {
                         state->pair.cut(left, right, minDisparity);
                         // It writes into the map it is given (an empty one crashes it): CV_8U,
                         // disparity x the scale factor, 0 unmatched; its speckle step marks the
                         // holes it does not fill with 1.
                         state->disparity8.create(state->pair.left.size(), CV_8U);
                         state->disparity8.setTo(0);
                         state->matcher->compute(state->pair.left, state->pair.right,
                                                 state->disparity8);
                         state->cropValid = state->disparity8 > 1;
                         state->disparity8.convertTo(state->cropPx, CV_32F, 1.0 / kBinaryBmScale);
                         state->cropPx.setTo(0.0f, ~state->cropValid);
                         placeShifted(state->cropPx, state->cropValid, left.size(), minDisparity,
                                      disparityPx, valid);
                     });
}

}  // namespace vgr::bench
