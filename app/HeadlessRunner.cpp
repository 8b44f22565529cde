#include "app/HeadlessRunner.h"

#include "app/CellConfiguration.h"
#include "app/ClosedLoopRunner.h"
#include "app/ExitCode.h"
#include "app/PlaybackWatch.h"
#include "app/RunRecording.h"
#include "app/ScenarioSetup.h"
#include "app/SoakRunner.h"
#include "core/recording/RecordingWriter.h"
#include "drivers/sim/SimCell.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <optional>

namespace vgr::app {

namespace {

using nlohmann::json;

json poseJson(const Pose& p) {
    const Vector6d v = poseToVector(p);
    return json{{"x_mm", v[0]},
                {"y_mm", v[1]},
                {"z_mm", v[2]},
                {"roll_deg", v[3] * 180.0 / M_PI},
                {"pitch_deg", v[4] * 180.0 / M_PI},
                {"yaw_deg", v[5] * 180.0 / M_PI}};
}

json truthJson(const sim::CellTruth& truth) {
    json objects = json::array();
    for (const auto& o : truth.objects)
        objects.push_back({{"name", o.name}, {"pose", poseJson(o.poseInBase)}});
    return json{{"camera_in_base", poseJson(truth.cameraInBase)}, {"objects", objects}};
}

}  // namespace

// The camera watches and the robot stays where it is: for recording a scene.
static int runWatch(const AppOptions& options, const sim::Scene& scene) {
    sim::SimCell cell(scene, options.seed);
    std::shared_ptr<Camera> camera = cell.camera();
    std::shared_ptr<Robot> robot = cell.robot();
    if (Status s = robot->connect(); !s) {
        std::fprintf(stderr, "vgr-operator: robot: %s\n", s.message().c_str());
        return kExitDriverFailed;
    }
    if (Status s = camera->start(); !s) {
        std::fprintf(stderr, "vgr-operator: camera: %s\n", s.message().c_str());
        return kExitDriverFailed;
    }

    RecordedSession session =
        simulatedRunSession(options, cell.scene(), camera->intrinsics(), "lockstep");
    std::optional<RecordingWriter> recorder;
    if (!options.recordDir.empty()) {
        recorder.emplace();
        const Status s = recorder->open(options.recordDir, recordingSessionJson(session));
        if (!s) {
            std::fprintf(stderr, "vgr-operator: --record: %s\n", s.message().c_str());
            return kExitBadInput;
        }
    }

    constexpr double kTickS = 0.01;
    const auto ticks = static_cast<long>(std::llround(options.durationS / kTickS));
    int frames = 0;
    for (long i = 1; i <= ticks; ++i) {
        for (const auto& frame : cell.advanceTo(static_cast<double>(i) * kTickS)) {
            ++frames;
            if (!recorder) continue;
            Status s = recorder->writeFrame(*frame);
            if (s) {
                json line{
                    {"type", "frame"}, {"sequence", frame->sequence}, {"t_s", frame->timestampS}};
                if (auto truth = cell.truthOfFrame(frame->sequence))
                    line["truth"] = truthJson(*truth);
                s = recorder->appendTelemetry(line.dump());
            }
            if (!s) {
                std::fprintf(stderr, "vgr-operator: --record: %s\n", s.message().c_str());
                return kExitOutputFailed;
            }
        }
    }
    camera->stop();
    robot->disconnect();
    if (recorder) {
        session.frames = frames;
        session.complete = true;
        if (Status s = recorder->close(recordingSessionJson(session)); !s) {
            std::fprintf(stderr, "vgr-operator: --record: %s\n", s.message().c_str());
            return kExitOutputFailed;
        }
    }
    std::printf("%s: %d frames in %.1f s simulated%s%s\n", cell.scene().name.c_str(), frames,
                options.durationS, recorder ? ", recorded to " : "",
                recorder ? options.recordDir.c_str() : "");
    return kExitFinished;
}

// The cell of a headless run: --cell, else the driver of --driver or the simulated cell of
// --scenario (with --robot's arm). A --driver headless cannot run is refused with the reason.
static Result<CellFile> headlessCell(const AppOptions& options) {
    using R = Result<CellFile>;
    if (!options.cellPath.empty()) return loadCell(options.cellPath);
    std::string cameraUri =
        "sim:" + (options.scenario.empty() ? std::string(kDefaultScenario) : options.scenario);
    if (!options.driver.empty()) {
        const std::string& d = options.driver;
        if (d.rfind("playback:", 0) == 0) {
            if (d.size() == std::string("playback:").size())
                return R::failure("--driver 'playback:': give the recording folder, playback:DIR");
            if (!options.scenario.empty())
                return R::failure("--driver " + d + " and --scenario: a playback has no scene; " +
                                  "drop --scenario");
            if (!options.robot.empty())
                return R::failure("--driver " + d + " and --robot: a recording has no robot to " +
                                  "move; drop --robot");
            if (options.modeGiven && options.mode != RunMode::Watch)
                return R::failure(
                    "--driver " + d + " --mode " + toString(options.mode) +
                    ": a recording cannot move a robot; a playback runs --mode watch");
            if (!options.recordDir.empty())
                return R::failure("--driver " + d + " and --record: the recording is already " +
                                  "on disk; drop --record");
            return cellFromDriverUri(d);
        }
        if (d == "sim" || d.rfind("sim:", 0) == 0) {
            if (!options.scenario.empty())
                return R::failure("--driver " + d +
                                  " and --scenario both name the scene; give one");
            if (d.size() > 4) cameraUri = d;
        } else {
            return R::failure("--driver '" + d +
                              "': a headless run takes sim, sim:SCENE or playback:DIR (a robot "
                              "is given with --robot egm:HOST:PORT)");
        }
    }
    CellFile cell = cellFromDriverUri(cameraUri);
    if (!options.robot.empty()) cell.robotUri = options.robot;
    return cell;
}

int runHeadless(const AppOptions& options) {
    auto cell = headlessCell(options);
    if (!cell) {
        std::fprintf(stderr, "vgr-operator: %s\n", cell.error().c_str());
        return kExitBadInput;
    }
    // A recording: perception over its frames, nothing moved.
    if (cell->cameraUri.rfind("playback:", 0) == 0) {
        if (options.modeGiven && options.mode != RunMode::Watch) {
            std::fprintf(stderr,
                         "vgr-operator: %s: camera.uri: a recording cannot move a robot; a "
                         "playback runs --mode watch\n",
                         cell->source.c_str());
            return kExitBadInput;
        }
        return runPlaybackWatch(options, cell.value());
    }
    if (cell->simulatedScene().empty()) {
        std::fprintf(stderr,
                     "vgr-operator: %s: camera.uri: a headless run is judged against the "
                     "simulated cell's truth; it needs the simulated camera (sim:SCENE), not %s\n",
                     cell->source.c_str(), cell->cameraUri.c_str());
        return kExitBadInput;
    }
    AppOptions run = options;
    run.scenario = cell->simulatedScene();
    if (cell->robotUri.rfind("egm:", 0) == 0) run.robot = cell->robotUri;
    auto scene = loadScenario(run);
    if (!scene) {
        std::fprintf(stderr, "vgr-operator: %s\n", scene.error().c_str());
        return kExitBadInput;
    }
    if (run.soakS) return runSoak(run, scene.value(), cell.value());
    if (run.mode == RunMode::Watch) return runWatch(run, scene.value());
    return runClosedLoop(run, scene.value(), cell.value());
}

}  // namespace vgr::app
