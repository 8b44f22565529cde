#include "app/TruthMeasurement.h"

#include "drivers/sim/StereoRenderer.h"

#include <algorithm>
#include <cmath>

namespace vgr::app {

std::optional<SurfaceUnderAxis> surfaceUnderAxis(const sim::CellTruth& truth) {
    if (truth.centreDepthMm <= 0.0) return std::nullopt;
    return SurfaceUnderAxis{truth.centreDepthMm,
                            std::acos(std::clamp(-truth.centreNormalInCamera.z(), -1.0, 1.0))};
}

std::optional<TruePath> truePathOf(const sim::SimCell& cell, const sim::CellTruth& truth,
                                   const ContourPoints& picked) {
    const auto start = cell.surfacePointAtPixel(truth, {picked.startPx.x, picked.startPx.y});
    const auto end = cell.surfacePointAtPixel(truth, {picked.endPx.x, picked.endPx.y});
    if (!start || !end) return std::nullopt;
    return TruePath{*start, *end};
}

std::optional<double> trueVisibleFraction(const sim::SimCell& cell, const sim::CellTruth& truth,
                                          const std::string& targetName) {
    const sim::ObjectTruth* t = truth.find(targetName);
    if (t == nullptr) return std::nullopt;
    const Intrinsics k = sim::intrinsicsOf(cell.scene().camera);
    const Pose baseInCamera = truth.cameraInBase.inverse();
    // 9 x 9 points, the outer ones 5 % inside the edges: a point on an edge may be missed by
    // the ray's rounding to the side face.
    constexpr int kGrid = 9;
    constexpr double kInset = 0.9;
    constexpr double kSeenWithinMm = 0.5;
    const bool disc = t->shape == sim::ObjectShape::Disc;
    int points = 0, seen = 0;
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            const double fx = kInset * (2.0 * i / (kGrid - 1) - 1.0);
            const double fy = kInset * (2.0 * j / (kGrid - 1) - 1.0);
            if (disc && fx * fx + fy * fy > kInset * kInset) continue;
            ++points;
            const Eigen::Vector3d p =
                t->poseInBase *
                Eigen::Vector3d(0.5 * fx * t->sizeMm.x(), 0.5 * fy * t->sizeMm.y(), 0.0);
            const Eigen::Vector3d c = baseInCamera * p;
            if (c.z() <= 0.0) continue;
            const Eigen::Vector2d pixel(k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy);
            if (pixel.x() < 0.0 || pixel.y() < 0.0 || pixel.x() > k.width - 1.0 ||
                pixel.y() > k.height - 1.0)
                continue;
            const auto hit = cell.surfacePointAtPixel(truth, pixel);
            if (hit && (*hit - p).norm() <= kSeenWithinMm) ++seen;
        }
    if (points == 0) return std::nullopt;
    return static_cast<double>(seen) / points;
}

std::optional<double> targetOffsetOnAxis(const sim::CellTruth& truth, const std::string& targetName,
                                         Axis axis, const Vector6d& heldAt) {
    const sim::ObjectTruth* t = truth.find(targetName);
    if (t == nullptr) return std::nullopt;
    const Pose inCamera = truth.cameraInBase.inverse() * t->poseInBase;
    if (!isLinear(axis)) return rpyFromRotation(inCamera.linear())[static_cast<int>(axis) - 3];
    const double offset = inCamera.translation()[static_cast<int>(axis)];
    return offset - heldAt[static_cast<int>(axis)];
}

}  // namespace vgr::app
