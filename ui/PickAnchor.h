#pragma once
// A picked pixel anchored on the surface it shows, in the robot base frame, so that its marker
// stays on the object while the camera moves: the contour start and end are picked in one
// image and must still be drawn in the right place while the robot runs the path.

#include "core/camera/Frame.h"
#include "core/geometry/Pose.h"

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include <optional>

namespace vgr::ui {

// The point on the ray of `pixel` at the depth measured there (or at the nearest measured
// pixel within `searchRadiusPx`), in the base frame; nullopt without depth nearby.
std::optional<Eigen::Vector3d> anchorPickedPixel(const Frame& frame, const Intrinsics& k,
                                                 const Pose& cameraInBase, cv::Point pixel,
                                                 int searchRadiusPx = 6);
// Where a base-frame point appears in the image of a camera at `cameraInBase` (pixels, not
// rounded); nullopt when it is behind the camera.
std::optional<Eigen::Vector2d> projectIntoImage(const Eigen::Vector3d& pointInBase,
                                                const Intrinsics& k, const Pose& cameraInBase);

}  // namespace vgr::ui
