#pragma once
// The one layout of a recording's session.json, written when the recording opens (complete:
// false) and rewritten when it closes (complete: true, with the frame count). PlaybackCamera
// reads its "camera" object. The layout is documented in docs/architecture.md.

#include "app/CommandLine.h"
#include "core/camera/Frame.h"
#include "drivers/sim/Scene.h"

#include <string>

namespace vgr::app {

std::string recordingSessionJson(const AppOptions& options, const sim::Scene& scene, int frames,
                                 bool complete);

// A recording made from the window (Record, Cell → Record…), of whatever camera the cell has.
struct WindowRecordingInfo {
    std::string cellName, cellSource;
    Intrinsics intrinsics;
    double nominalFps = 30.0;  // the camera's rate until the frames' own rate is known
};
// The same layout, with mode "window" and clock "realtime"; `fps` is the rate the frames came
// at (0: not known yet, the nominal rate is written).
std::string windowRecordingSessionJson(const WindowRecordingInfo& info, int frames, double fps,
                                       bool complete);

}  // namespace vgr::app
