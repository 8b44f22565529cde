#include "app/RecordingSession.h"

#include <nlohmann/json.hpp>

namespace vgr::app {

std::string recordingSessionJson(const RecordedSession& s) {
    nlohmann::json camera{{"width", s.camera.width},
                          {"height", s.camera.height},
                          {"fx", s.camera.fx},
                          {"fy", s.camera.fy},
                          {"cx", s.camera.cx},
                          {"cy", s.camera.cy},
                          {"baseline_mm", s.camera.baselineMm}};
    if (s.fps) camera["fps"] = *s.fps;
    nlohmann::json session{{"application", "vgr-operator " VGR_VERSION},
                           {"cell", s.cell},
                           {"source", s.source},
                           {"mode", s.mode},
                           {"clock", s.clock},
                           {"camera", camera},
                           {"frames", s.frames},
                           {"complete", s.complete}};
    if (s.seed) session["seed"] = *s.seed;
    if (s.durationS) session["duration_s"] = *s.durationS;
    return session.dump(2);
}

}  // namespace vgr::app
