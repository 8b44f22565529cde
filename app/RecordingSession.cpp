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

}  // namespace vgr::app
