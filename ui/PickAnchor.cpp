#include "ui/PickAnchor.h"

#include "ui/CloudScene.h"

namespace vgr::ui {

std::optional<Eigen::Vector3d> anchorPickedPixel(const Frame& frame, const Intrinsics& k,
                                                 const Pose& cameraInBase, cv::Point pixel,
                                                 int searchRadiusPx) {
    if (!(k.fx > 0.0) || !(k.fy > 0.0)) return std::nullopt;
    const auto measured = cloudPointNear(frame.cloud, pixel, searchRadiusPx);
    if (!measured || !(measured->z() > 0.0)) return std::nullopt;
    // On the picked pixel's own ray, so the marker starts exactly where the operator clicked.
    const double z = measured->z();
    const Eigen::Vector3d inCamera((pixel.x - k.cx) / k.fx * z, (pixel.y - k.cy) / k.fy * z, z);
    return cameraInBase * inCamera;
}

std::optional<Eigen::Vector2d> projectIntoImage(const Eigen::Vector3d& pointInBase,
                                                const Intrinsics& k, const Pose& cameraInBase) {
    const Eigen::Vector3d p = cameraInBase.inverse() * pointInBase;
    if (!(p.z() > 1e-6)) return std::nullopt;
    return Eigen::Vector2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
}

}  // namespace vgr::ui
