#include "app/PlaybackWatch.h"

#include "app/CellConfiguration.h"
#include "app/ExitCode.h"
#include "core/perception/TargetObservation.h"
#include "core/recording/RecordingWriter.h"
#include "core/runtime/RunStatistics.h"
#include "core/runtime/TrackingStage.h"
#include "drivers/playback/PlaybackCamera.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <map>

namespace vgr::app {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

json timing(const std::vector<double>& ms) {
    if (ms.empty()) return json{{"samples", 0}};
    return json{{"samples", ms.size()},
                {"median", percentile(ms, 0.5)},
                {"p99", percentile(ms, 0.99)},
                {"max", percentile(ms, 1.0)}};
}

int fail(int code, const std::string& message) {
    std::fprintf(stderr, "vgr-operator: %s\n", message.c_str());
    return code;
}

}  // namespace

int runPlaybackWatch(const AppOptions& options, const CellFile& cell) {
    const std::string dir = cell.cameraUri.substr(std::string("playback:").size());
    auto opened = PlaybackCamera::open(dir);
    if (!opened) return fail(kExitDriverFailed, "camera: " + opened.error());
    PlaybackCamera& camera = *opened.value();
    auto config = makeCellConfiguration(options, cell, std::nullopt);
    if (!config) return fail(kExitBadInput, config.error());

    const PoseHistory noCameraPoses(1);  // a recording has no robot: the camera's pose is unknown
    TrackingStage tracking(config->perception, noCameraPoses);
    tracking.setIntrinsics(camera.intrinsics());

    json perFrame = json::array();
    std::map<std::string, int> statusCounts;
    std::vector<double> readMs, perceptionMs;
    int damaged = 0;
    bool selectionAsked = false;
    std::string selectionProblem;
    bool selected = false;
    const auto runStart = Clock::now();
    for (std::size_t i = 0; i < camera.frameCount(); ++i) {
        json line{{"index", i}, {"file", camera.framePath(i) + ".pcd"}};
        const auto readStart = Clock::now();
        auto frame = camera.readFrame(i);
        const double readTook = msSince(readStart);
        if (!frame) {
            ++damaged;
            line["status"] = "damaged";
            line["problem"] = frame.error();
            std::fprintf(stderr, "vgr-operator: playback: %s (skipped)\n", frame.error().c_str());
            perFrame.push_back(std::move(line));
            ++statusCounts["damaged"];
            continue;
        }
        readMs.push_back(readTook);
        line["read_ms"] = readTook;
        // The target is picked on the first good frame, as the operator would click it.
        if (options.selectPx && !selectionAsked) {
            tracking.requestSelect({options.selectPx->first, options.selectPx->second});
            selectionAsked = true;
        }
        const auto perceiveStart = Clock::now();
        TrackingResult result = tracking.process(frame.value());
        const double perceiveTook = msSince(perceiveStart);
        if (!result.problem.empty() && selectionProblem.empty() && !selected)
            selectionProblem = result.problem;
        const TargetObservation& obs = *result.observation;
        if (obs.status == TargetStatus::Locked) selected = true;
        const std::string status = toString(obs.status);
        ++statusCounts[status];
        line["status"] = status;
        if (!obs.reason.empty()) line["reason"] = obs.reason;
        if (result.perceptionMs) {
            perceptionMs.push_back(perceiveTook);
            line["perception_ms"] = perceiveTook;
        }
        if (obs.hasPose()) {
            const Eigen::Vector3d p = obs.pose.translation();
            line["position_mm"] = {p.x(), p.y(), p.z()};
            line["centroid_px"] = {obs.centroidPx.x, obs.centroidPx.y};
        }
        perFrame.push_back(std::move(line));
    }

    json report{{"source", "playback:" + dir},
                {"clock", "playback"},
                {"frames", camera.frameCount()},
                {"good_frames", static_cast<int>(camera.frameCount()) - damaged},
                {"damaged_frames", damaged},
                {"status_counts", statusCounts},
                {"read_ms", timing(readMs)},
                {"perception_ms", timing(perceptionMs)},
                {"wall_s", msSince(runStart) / 1000.0},
                {"per_frame", perFrame}};
    if (options.selectPx) {
        report["select_px"] = {options.selectPx->first, options.selectPx->second};
        report["selected"] = selected;
        if (!selected && !selectionProblem.empty()) report["selection_problem"] = selectionProblem;
    }
    const std::string text = report.dump(2);
    if (!options.reportPath.empty()) {
        const Status s = writeFileAtomically(options.reportPath, text + "\n");
        if (!s) return fail(kExitOutputFailed, "--report: " + s.message());
    }
    std::printf("%s\n", text.c_str());
    if (damaged > 0)
        return fail(kExitStopped, "playback: " + std::to_string(damaged) + " of " +
                                      std::to_string(camera.frameCount()) +
                                      " frames are damaged (listed in the report)");
    if (options.selectPx && !selected)
        return fail(kExitStopped, "playback: no target at the --select pixel" +
                                      (selectionProblem.empty() ? "" : ": " + selectionProblem));
    return kExitFinished;
}

}  // namespace vgr::app
