#include "app/TruthMeasurement.h"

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
