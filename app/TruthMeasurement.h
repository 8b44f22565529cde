#pragma once
// What the simulator's ground truth says about a run, frame by frame: the surface under the
// optical axis (contour runs) and the target's offset on the stepped axis (step runs). The
// report (RunReport) is built from these, never from what the camera measured.

#include "core/control/Axis.h"
#include "drivers/sim/SimCell.h"

#include <optional>

namespace vgr::app {

struct SurfaceUnderAxis {
    double rangeMm = 0.0;  // along the optical axis
    double tiltRad = 0.0;  // of the optical axis against the surface's inward normal
};

// Absent when the optical axis meets no surface.
std::optional<SurfaceUnderAxis> surfaceUnderAxis(const sim::CellTruth& truth);

// The target's offset on `axis` in the camera frame (mm; radians for the angles), the standoff
// taken off z: what a step on that axis moves.
std::optional<double> targetOffsetOnAxis(const sim::CellTruth& truth, const std::string& targetName,
                                         Axis axis, double standoffMm);

}  // namespace vgr::app
