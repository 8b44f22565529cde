#pragma once
// The one layout of a recording's session.json, written when the recording opens (complete:
// false) and rewritten when it closes (complete: true, with the frame count). PlaybackCamera
// reads its "camera" object. The layout is documented in docs/architecture.md.

#include "core/camera/Frame.h"

#include <cstdint>
#include <optional>
#include <string>

namespace vgr::app {

struct RecordedSession {
    std::string cell;                   // the cell's (or the simulated scene's) name
    std::string source;                 // the file or built-in it came from
    std::string mode;                   // track, contour, step, watch
    std::optional<std::uint64_t> seed;  // a simulated cell's
    std::optional<double> durationS;    // what was asked, when a run was asked for a duration
    std::string clock;                  // lockstep or realtime
    Intrinsics camera;                  // as the camera driver reports them
    std::optional<double> fps;          // the camera's frame rate, where it is known beforehand
    int frames = 0;
    bool complete = false;
};

std::string recordingSessionJson(const RecordedSession& session);

}  // namespace vgr::app
