#include "app/RecordingSession.h"

#include "app/CellConfiguration.h"

#include <nlohmann/json.hpp>

namespace vgr::app {

std::string recordingSessionJson(const AppOptions& options, const sim::Scene& scene, int frames,
                                 bool complete) {
    const nlohmann::json session{{"application", "vgr-operator " VGR_VERSION},
                                 {"scenario", scene.name},
                                 {"scene_source", scene.source},
                                 {"mode", toString(options.mode)},
                                 {"seed", options.seed},
                                 {"duration_s", options.durationS},
                                 {"clock", options.realtime ? "realtime" : "lockstep"},
                                 {"camera", cameraJson(scene)},
                                 {"frames", frames},
                                 {"complete", complete}};
    return session.dump(2);
}

std::string windowRecordingSessionJson(const WindowRecordingInfo& info, int frames, double fps,
                                       bool complete) {
    const Intrinsics& in = info.intrinsics;
    const nlohmann::json camera{{"width", in.width},
                                {"height", in.height},
                                {"fx", in.fx},
                                {"fy", in.fy},
                                {"cx", in.cx},
                                {"cy", in.cy},
                                {"baseline_mm", in.baselineMm},
                                {"fps", fps > 0.0 ? fps : info.nominalFps}};
    const nlohmann::json session{{"application", "vgr-operator " VGR_VERSION},
                                 {"scenario", info.cellName},
                                 {"scene_source", info.cellSource},
                                 {"mode", "window"},
                                 {"clock", "realtime"},
                                 {"camera", camera},
                                 {"frames", frames},
                                 {"complete", complete}};
    return session.dump(2);
}

}  // namespace vgr::app
