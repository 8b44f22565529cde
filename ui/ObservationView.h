#pragma once
// Turns perception's TargetObservation into what the two views draw: the image overlay (target
// border, candidates with their scores and reasons, band-pass mask, prediction, measured axes)
// and the target part of the cloud scene (target points, fitted plane and normal).

#include "core/camera/Frame.h"
#include "core/perception/TargetObservation.h"
#include "ui/CloudScene.h"
#include "ui/ImageOverlay.h"

namespace vgr::ui {

// Fills the perception part of `overlay`; leaves the operator's picks as they are.
void addObservationToOverlay(const TargetObservation& observation, const Intrinsics& intrinsics,
                             ImageOverlay& overlay);
// Which axes of a tracked target are predicted rather than measured in this frame, for the
// operator ("x, y predicted"; "position predicted: target hidden"); empty when all are measured
// or nothing is tracked.
QString predictedAxesNote(const TargetObservation& observation);
// Target points (band-pass mask inside the chosen blob) and the plane at the target pose.
void addObservationToCloudScene(const TargetObservation& observation, const Intrinsics& intrinsics,
                                CloudScene& scene);

}  // namespace vgr::ui
