#pragma once
// Organized clouds with known truth for the perception tests: flat rectangular plates or discs
// with any pose in the camera frame over a flat table, rendered by casting one ray per pixel
// through a pinhole camera. Optionally: depth noise, holes (pixels without depth), outliers.

#include "core/camera/Frame.h"
#include "core/geometry/Pose.h"

#include <opencv2/core/mat.hpp>

#include <vector>

namespace vgr::test {

struct Plate {
    // Centre of the top face in the camera frame (mm); normal toward the camera from the slant
    // (pitch = atan(dz/dx), roll = atan(dz/dy)); the length axis at `yawRad` in the image.
    Eigen::Vector3d centreMm{0.0, 0.0, 600.0};
    double pitchRad = 0.0;
    double rollRad = 0.0;
    double yawRad = 0.0;
    double lengthMm = 140.0;
    double widthMm = 90.0;
    bool disc = false;  // a disc of diameter lengthMm instead of the rectangle
};

struct Hole {
    cv::Point2i centrePx;
    int radiusPx = 3;
};

struct SyntheticScene {
    Intrinsics camera;
    std::vector<Plate> plates;
    double tableDepthMm = 900.0;  // fronto-parallel table behind the plates (<= 0: none)
    double depthNoiseMm = 0.0;    // 1-sigma, along the ray
    std::vector<Hole> holes;
    double outlierRate = 0.0;  // share of pixels thrown to a random far depth
    unsigned seed = 1;
};

struct RenderedScene {
    Frame frame;
    cv::Mat plateIndex;  // CV_32S: index of the plate seen at each pixel, -1 for table/none
};

// The target frame of a plate: z = normal toward the camera, x = length axis.
Eigen::Matrix3d plateRotation(const Plate& plate);
RenderedScene render(const SyntheticScene& scene, std::uint64_t sequence = 1, double timeS = 0.0);
// The image position of a camera-frame point.
cv::Point2d project(const Intrinsics& camera, const Eigen::Vector3d& p);
// Truth of the visible part of plate `index`: pixel centroid from the rendered index image.
cv::Point2d visibleCentroid(const RenderedScene& rendered, int index);
// Where the ray through `pixel` meets the plate's plane.
Eigen::Vector3d rayOnPlate(const Intrinsics& camera, const Plate& plate, cv::Point2d pixel);

}  // namespace vgr::test
