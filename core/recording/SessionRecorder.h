#pragma once
// Recording the live session from the window: what the GUI asks of the application (start into
// a folder, stop) and what it shows (elapsed time, frames, size on disk, why it stopped). The
// application implements it over the camera of the open cell; every call returns at once.

#include "core/common/Status.h"

#include <cstdint>
#include <string>

namespace vgr {

struct RecordingProgress {
    bool active = false;         // recording now
    std::uint64_t take = 0;      // 1 for the first recording of the session, then 2, ...
    std::string dir;             // of the current or last recording
    int frames = 0;              // written
    int framesSkipped = 0;       // published by the camera while a frame was being written
    std::uint64_t bytes = 0;     // on disk
    double elapsedS = 0.0;       // since it started (frozen when it stopped)
    std::string stoppedBecause;  // empty: running, or stopped by the operator; else the failure
};

class SessionRecorder {
  public:
    virtual ~SessionRecorder() = default;
    // Opens DIR (new, or empty) and records every frame into it until stopped.
    virtual Status startRecording(const std::string& dir) = 0;
    // Returns at once: the recorder finishes the frame in flight and closes the recording
    // (session.json complete) on its own thread; recordingProgress().active is false then.
    virtual void stopRecording() = 0;
    virtual RecordingProgress recordingProgress() const = 0;
};

}  // namespace vgr
