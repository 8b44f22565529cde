#include "core/recording/RecordingSessionFile.h"

#include "core/common/JsonReader.h"

namespace vgr {

Result<RecordedCamera> parseRecordedCamera(const std::string& text, const std::string& sourceName) {
    using R = Result<RecordedCamera>;
    auto document = parseJsonText(text, sourceName);
    if (!document) return R::failure(document.error());
    JsonProblems problems(sourceName);
    if (!JsonReader::expectObject(document.value(), "", problems))
        return R::failure(problems.joined());
    // Only "camera" is read; the other keys describe the run, and a newer writer may add some.
    JsonReader session(document.value(), "", problems);
    const nlohmann::json* node = session.child("camera");
    if (node == nullptr) {
        problems.add("camera", "missing (the camera the recording was made with)");
        return R::failure(problems.joined());
    }
    if (!JsonReader::expectObject(*node, "camera", problems)) return R::failure(problems.joined());
    JsonReader camera(*node, "camera", problems);
    RecordedCamera out;
    Intrinsics& k = out.intrinsics;
    const NumberRange side = NumberRange::closed(1, 1 << 16);
    k.width = camera.integer("width", k.width, side, true);
    k.height = camera.integer("height", k.height, side, true);
    const NumberRange focal{0.0, 1e7, true, false};
    k.fx = camera.number("fx", k.fx, focal, true);
    k.fy = camera.number("fy", k.fy, focal, true);
    k.cx = camera.number("cx", k.cx, NumberRange::closed(0.0, k.width), true);
    k.cy = camera.number("cy", k.cy, NumberRange::closed(0.0, k.height), true);
    k.baselineMm = camera.number("baseline_mm", 0.0, NumberRange::closed(0.0, 1e4));
    out.fps = camera.number("fps", 30.0, NumberRange{0.0, 1000.0, true, true});
    if (!problems.empty()) return R::failure(problems.joined());
    return out;
}

}  // namespace vgr
