#pragma once
// What the cloud view shows, as plain view data: the organized cloud (camera frame, mm), which
// of its points belong to the target, the target's fitted plane and normal, the contour path.

#include "core/camera/Frame.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace vgr::ui {

struct TargetPlane {
    Eigen::Vector3d centreMm = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit length
    double sizeMm = 110.0;                              // edge of the square drawn for the plane
};

struct CloudScene {
    std::shared_ptr<const Frame> frame;  // its `cloud` is drawn; (0,0,0) and NaN are skipped
    Intrinsics intrinsics;               // for the camera frustum
    cv::Mat targetMask;                  // CV_8UC1, cloud size; non-zero = a target point
    std::optional<TargetPlane> plane;
    std::vector<Eigen::Vector3d> contourPathMm;
};

// The measured point nearest to `pixel` within `searchRadiusPx`, or nullopt when none is valid.
std::optional<Eigen::Vector3d> cloudPointNear(const cv::Mat& cloud, cv::Point pixel,
                                              int searchRadiusPx = 6);
// Valid cloud points sampled along the image segment from `start` to `end`: the surface the
// contour mode will follow, as the operator sees it before pressing Start.
std::vector<Eigen::Vector3d> contourPathOnCloud(const cv::Mat& cloud, cv::Point start,
                                                cv::Point end, int samples = 64);

}  // namespace vgr::ui
