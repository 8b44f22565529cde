#pragma once
// Writes a recording folder incrementally, so a crash loses at most the frame in flight:
//   DIR/session.json        what was recorded (rewritten atomically at open and at close)
//   DIR/frames/NNNNNN.pcd   organized cloud, binary PCD
//   DIR/frames/NNNNNN.png   left image
//   DIR/frames/NNNNNN_right.png  right image, when the camera has one
//   DIR/telemetry.jsonl     one JSON object per line (frames, control ticks)
// It does file I/O: call it from a recorder or runner thread, never from the control tick.

#include "core/camera/Frame.h"
#include "core/common/AtomicFile.h"  // writeFileAtomically, used here for session.json
#include "core/common/Status.h"

#include <fstream>
#include <string>

namespace vgr {

class RecordingWriter {
  public:
    // Creates DIR (and DIR/frames); refuses a folder that already holds a recording.
    Status open(const std::string& dir, const std::string& sessionJson);
    Status writeFrame(const Frame& frame);
    Status appendTelemetry(const std::string& jsonLine);
    // Rewrites session.json with the final description and flushes everything.
    Status close(const std::string& sessionJson);
    int framesWritten() const { return framesWritten_; }
    const std::string& dir() const { return dir_; }

  private:
    std::string dir_;
    std::ofstream telemetry_;
    int framesWritten_ = 0;
};

}  // namespace vgr
