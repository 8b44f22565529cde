#include "app/CellRecorder.h"

#include "app/RecordingSession.h"
#include "app/RunTelemetry.h"
#include "core/perception/TargetObservation.h"
#include "drivers/sim/SimCell.h"

#include <nlohmann/json.hpp>

namespace vgr::app {

CellRecorder::CellRecorder(CellSession& cell) : cell_(cell) {}

CellRecorder::~CellRecorder() { recorder_.reset(); }  // waits for the last frame and the close

Status CellRecorder::startRecording(const std::string& dir) {
    if (recorder_ && recorder_->progress().active)
        return Status::failure(recorder_->progress().dir + ": a recording is already running");
    recorder_.reset();  // the previous take, stopped: its thread has ended or ends now
    const std::shared_ptr<Camera> camera = cell_.camera();
    if (!camera) return Status::failure("recording: the cell has no camera");
    WindowRecordingInfo info;
    info.cellName = cell_.cellFile().name;
    info.cellSource = cell_.cellFile().source;
    info.intrinsics = camera->intrinsics();
    if (const auto& sim = cell_.simCell()) info.nominalFps = sim->scene().camera.fps;

    LiveRecorder::Settings settings;
    settings.dir = dir;
    settings.keepFreeBytes = keepFreeBytes_;
    settings.sessionJson = [info](int frames, double fps, bool complete) {
        return windowRecordingSessionJson(info, frames, fps, complete);
    };
    // Called on the recorder's thread: the snapshot and the simulator's truth are thread-safe.
    OperatorSession* session = &cell_.session();
    const std::shared_ptr<sim::SimCell> sim = cell_.simCell();
    settings.telemetryLine = [session, sim](const Frame& frame) {
        const auto snapshot = session->snapshot();
        TargetObservation none;
        none.reason = "no observation yet";
        const TargetObservation& observation =
            snapshot && snapshot->observation ? *snapshot->observation : none;
        std::optional<sim::CellTruth> truth;
        std::string target;
        if (sim) {
            truth = sim->truthOfFrame(frame.sequence);
            target = sim->scene().defaults.trackTarget;
        }
        auto line = nlohmann::json::parse(
            frameTelemetryLine(frame, observation, truth ? &*truth : nullptr, target));
        // Perception answers a frame after it is published: the observation is of this frame.
        line["observation_sequence"] = observation.frameSequence;
        if (snapshot) {
            line["mode"] = toString(snapshot->mode);
            const Vector6d tool = poseToVector(snapshot->robot.toolInBase);
            line["tool"] = {tool[0], tool[1], tool[2], tool[3], tool[4], tool[5]};
        }
        return line.dump();
    };
    recorder_ = std::make_unique<LiveRecorder>(camera->frames(), std::move(settings), ++takes_);
    return recorder_->start();
}

void CellRecorder::stopRecording() {
    if (recorder_) recorder_->requestStop();
}

RecordingProgress CellRecorder::recordingProgress() const {
    if (!recorder_) return {};
    return recorder_->progress();
}

}  // namespace vgr::app
