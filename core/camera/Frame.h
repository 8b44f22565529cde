#pragma once
// What a camera delivers: one time-stamped stereo frame with its organized point cloud.

#include <opencv2/core/mat.hpp>

#include <cstdint>

namespace vgr {

// Pinhole intrinsics of the left (reference) camera, in pixels, plus the stereo baseline.
struct Intrinsics {
    int width = 640;
    int height = 480;
    double fx = 1000.0;
    double fy = 1000.0;
    double cx = 319.5;
    double cy = 239.5;
    double baselineMm = 90.0;
};

struct Frame {
    std::uint64_t sequence = 0;
    double timestampS = 0.0;  // capture time on the cell's clock
    cv::Mat left;             // CV_8UC1, width x height
    cv::Mat right;            // CV_8UC1, may be empty when the driver has no right image
    // CV_32FC3, width x height, millimetres in the left camera frame (x right, y down, z
    // forward). Points the sensor could not measure are stored as (0,0,0), as stereo cameras
    // do; perception turns them into NaN.
    cv::Mat cloud;
};

}  // namespace vgr
