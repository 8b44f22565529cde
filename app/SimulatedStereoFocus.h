#pragma once
// A matching simulated camera ("depth": "matched") matches where the tracker expects its target
// next: after each frame's perception, the lockstep runners hand the cell the predicted region.

#include "core/perception/TargetObservation.h"
#include "core/stereo/StereoFocusPrediction.h"
#include "drivers/sim/SimCell.h"

namespace vgr::app {

inline void focusSimulatedMatcher(sim::SimCell& cell, const TargetObservation* observation,
                                  const Intrinsics& intrinsics) {
    if (!cell.scene().camera.matchedDepth || !observation) return;
    cell.setStereoFocus(
        stereo::predictFocus(*observation, intrinsics, 1.0 / cell.scene().camera.fps));
}

}  // namespace vgr::app
