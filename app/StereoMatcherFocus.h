#pragma once
// A camera with a stereo matcher (the stereo camera, or a simulated one with "depth":
// "matched") matches where the tracker expects its target next: after each frame's perception,
// the runners (the lockstep ones, and the real-time runtime's tracker thread) hand the camera
// the predicted region. One place for all of them.

#include "core/perception/TargetObservation.h"
#include "core/stereo/StereoFocusPrediction.h"
#include "drivers/Camera.h"

namespace vgr::app {

inline void focusStereoMatcher(Camera& camera, const TargetObservation* observation,
                               const Intrinsics& intrinsics) {
    StereoMatching* matching = camera.stereoMatching();
    if (!matching || !observation) return;
    matching->setStereoFocus(
        stereo::predictFocus(*observation, intrinsics, matching->frameIntervalS()));
}

}  // namespace vgr::app
