#pragma once
// The part of a recording's session.json that playback needs: the camera it was recorded with
// (intrinsics, baseline, frame rate). The rest of the file (scenario, seed, ...) describes the
// run and is not read back. Every value is checked, and a problem names the file and the field.

#include "core/camera/Frame.h"
#include "core/common/Status.h"

#include <string>

namespace vgr {

struct RecordedCamera {
    Intrinsics intrinsics;
    double fps = 30.0;
};

// `text` is session.json's content; `sourceName` names it in messages.
Result<RecordedCamera> parseRecordedCamera(const std::string& text, const std::string& sourceName);

}  // namespace vgr
