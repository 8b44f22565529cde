#include "core/stereo/DisparityMatcher.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace vgr::stereo {

namespace {

int sgbmMode(MatcherAlgorithm a) {
    switch (a) {
        case MatcherAlgorithm::SgbmHH:
            return cv::StereoSGBM::MODE_HH;
        case MatcherAlgorithm::Sgbm3Way:
            return cv::StereoSGBM::MODE_SGBM_3WAY;
        default:
            return cv::StereoSGBM::MODE_SGBM;
    }
}

}  // namespace

cv::Ptr<cv::StereoSGBM> createSgbm(const StereoMatcherSettings& s) {
    return cv::StereoSGBM::create(s.minDisparity, s.numDisparities, s.blockSize, s.effectiveP1(),
                                  s.effectiveP2(), s.disp12MaxDiff, s.preFilterCap,
                                  s.uniquenessRatio, s.speckleWindowSize, s.speckleRange,
                                  sgbmMode(s.algorithm));
}

DisparityMatcher::DisparityMatcher(const StereoMatcherSettings& s) : settings_(s) {
    if (s.algorithm == MatcherAlgorithm::Bm) {
        bm_ = cv::StereoBM::create(s.numDisparities, s.blockSize);
        bm_->setMinDisparity(s.minDisparity);
        bm_->setUniquenessRatio(s.uniquenessRatio);
        bm_->setTextureThreshold(s.textureThreshold);
        bm_->setSpeckleWindowSize(s.speckleWindowSize);
        bm_->setSpeckleRange(s.speckleRange);
        bm_->setDisp12MaxDiff(s.disp12MaxDiff);
        bm_->setPreFilterCap(s.preFilterCap);
    } else {
        sgbm_ = createSgbm(s);
    }
}

void DisparityMatcher::computeFixedPoint(const cv::Mat& left, const cv::Mat& right,
                                         cv::Mat& disparity16, int minDisparity,
                                         int numDisparities) {
    if (bm_) {
        bm_->setMinDisparity(minDisparity);
        bm_->setNumDisparities(numDisparities);
        bm_->compute(left, right, disparity16);
    } else {
        sgbm_->setMinDisparity(minDisparity);
        sgbm_->setNumDisparities(numDisparities);
        sgbm_->compute(left, right, disparity16);
    }
}

void fixedPointToPixels(const cv::Mat& disparity16, int minDisparity, cv::Mat& disparityPx,
                        cv::Mat& valid) {
    // The smallest fixed-point value that is a match: inside the band and in front of infinity.
    const short lowest = static_cast<short>(std::max(minDisparity * 16, 1));
    cv::compare(disparity16, cv::Scalar(lowest), valid, cv::CMP_GE);
    disparity16.convertTo(disparityPx, CV_32F, 1.0 / 16.0);
    disparityPx.setTo(0.0f, ~valid);
}

void dropUntexturedMatches(const cv::Mat& left, const StereoMatcherSettings& s,
                           cv::Mat& disparityPx, cv::Mat& valid) {
    if (s.algorithm == MatcherAlgorithm::Bm || s.textureThreshold <= 0) return;
    cv::Mat sobel;
    cv::Sobel(left, sobel, CV_16S, 1, 0, 3);
    sobel = cv::min(cv::abs(sobel), s.preFilterCap);
    cv::Mat texture;
    cv::boxFilter(sobel, texture, CV_32S, cv::Size(s.blockSize, s.blockSize), cv::Point(-1, -1),
                  false, cv::BORDER_REPLICATE);
    const cv::Mat plain = texture < s.textureThreshold;
    valid.setTo(0, plain);
    disparityPx.setTo(0.0f, plain);
}

}  // namespace vgr::stereo
