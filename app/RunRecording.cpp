#include "app/RunRecording.h"

#include "app/RunTelemetry.h"

namespace vgr::app {

RecordedSession simulatedRunSession(const AppOptions& options, const sim::Scene& scene,
                                    const Intrinsics& camera, const std::string& clock) {
    RecordedSession s;
    s.cell = scene.name;
    s.source = scene.source;
    s.mode = toString(options.mode);
    s.seed = options.seed;
    s.durationS = options.durationS;
    s.clock = clock;
    s.camera = camera;
    s.fps = scene.camera.fps;
    return s;
}

Status RunRecording::open(const std::string& dir, RecordedSession session) {
    session_ = std::move(session);
    session_.frames = 0;
    session_.complete = false;
    return named(writer_.open(dir, recordingSessionJson(session_)));
}

Status RunRecording::addFrame(const Frame& frame, const TargetObservation& observation,
                              const sim::CellTruth* truth, const std::string& targetName) {
    Status s = writer_.writeFrame(frame);
    if (s) s = writer_.appendTelemetry(frameTelemetryLine(frame, observation, truth, targetName));
    if (s) ++session_.frames;
    return named(s);
}

Status RunRecording::addTick(double t, const RobotState& robot, const ControlStage& control,
                             const ControlOutput& out) {
    return named(writer_.appendTelemetry(tickTelemetryLine(t, robot, control, out)));
}

Status RunRecording::close() {
    session_.complete = true;
    return named(writer_.close(recordingSessionJson(session_)));
}

}  // namespace vgr::app
