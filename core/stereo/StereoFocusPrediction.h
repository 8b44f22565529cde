#pragma once
// Where the tracker expects its target in the next frame, as a stereo focus: the chosen blob's
// outline moved by the track's velocity over one frame, with a margin, and the disparity band
// of the target's depth. The stereo step matches there at full quality (StereoPipeline::
// processFocused). Nothing without a measured or confidently predicted target: then the whole
// frame is matched.

#include "core/camera/Frame.h"
#include "core/perception/TargetObservation.h"
#include "core/stereo/StereoPipeline.h"

#include <optional>

namespace vgr::stereo {

struct FocusPredictionSettings {
    double marginPx = 16.0;     // around the outline, beyond the predicted motion
    double depthBandMm = 40.0;  // the band: the target's depth +- this
};

std::optional<StereoFocus> predictFocus(const TargetObservation& observation,
                                        const Intrinsics& camera, double frameIntervalS,
                                        const FocusPredictionSettings& settings = {});

}  // namespace vgr::stereo
