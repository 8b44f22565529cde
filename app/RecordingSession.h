#pragma once
// The one layout of a recording's session.json, written when the recording opens (complete:
// false) and rewritten when it closes (complete: true, with the frame count). PlaybackCamera
// reads its "camera" object. The layout is documented in docs/architecture.md.

#include "app/CommandLine.h"
#include "drivers/sim/Scene.h"

#include <string>

namespace vgr::app {

std::string recordingSessionJson(const AppOptions& options, const sim::Scene& scene, int frames,
                                 bool complete);

}  // namespace vgr::app
