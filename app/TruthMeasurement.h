#pragma once
// What the simulator's ground truth says about a run, frame by frame: the surface under the
// optical axis (contour runs) and the target's offset on the stepped axis (step runs). The
// report (RunReport) is built from these, never from what the camera measured.

#include "core/control/Axis.h"
#include "core/geometry/Pose.h"
#include "core/runtime/TrackingStage.h"
#include "drivers/sim/SimCell.h"

#include <optional>

namespace vgr::app {

struct SurfaceUnderAxis {
    double rangeMm = 0.0;  // along the optical axis
    double tiltRad = 0.0;  // of the optical axis against the surface's inward normal
};

// Absent when the optical axis meets no surface.
std::optional<SurfaceUnderAxis> surfaceUnderAxis(const sim::CellTruth& truth);

// The path the operator picked, by the truth: the surface points under the picked pixels in
// the frame the camera measured them on. A contour's travel is judged against it, not against
// the path as the camera measured it, which a wrong camera mount puts somewhere else in the
// base frame. Absent when a pixel's ray meets no surface.
struct TruePath {
    Eigen::Vector3d startMm = Eigen::Vector3d::Zero();
    Eigen::Vector3d endMm = Eigen::Vector3d::Zero();
};
std::optional<TruePath> truePathOf(const sim::SimCell& cell, const sim::CellTruth& truth,
                                   const ContourPoints& picked);

// The share of the target's top face the left camera sees in a frame, by the truth: a grid of
// points over the face (inside the circle for a disc), each seen when it lies in the image and
// the first surface along its pixel's ray is that point. 0 when the target is hidden in full
// (by another object, or out of the image); absent when the scene has no such object.
std::optional<double> trueVisibleFraction(const sim::SimCell& cell, const sim::CellTruth& truth,
                                          const std::string& targetName);

// The target's offset on `axis` in the camera frame (mm; radians for the angles) from where the
// loops hold it at rest (`heldAt`, ControlStage::defaultSetpoints): what a step on that axis
// moves.
std::optional<double> targetOffsetOnAxis(const sim::CellTruth& truth, const std::string& targetName,
                                         Axis axis, const Vector6d& heldAt);

}  // namespace vgr::app
