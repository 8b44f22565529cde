#pragma once
// OpenCV's alternative to the step's hand-written band-pass (bandPassMask), for the benchmark's
// "band-pass" rows, which also check that both give the same mask: one cv::inRange over x, y
// and z (finite x and y, z in the band clipped to (0, zMax]).

#include <opencv2/core/mat.hpp>

namespace vgr::bench {

int inRangeBandPass(const cv::Mat& cloud, double zMaxMm, double centreMm, double halfWidthMm,
                    cv::Mat& mask);

}  // namespace vgr::bench
