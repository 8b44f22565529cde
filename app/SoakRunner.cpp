#include "app/SoakRunner.h"

#include "app/CellConfiguration.h"
#include "app/ExitCode.h"
#include "core/recording/RecordingWriter.h"
#include "core/runtime/RealtimeRuntime.h"
#include "drivers/CameraMountedRobot.h"
#include "drivers/sim/SimCell.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>
#include <vector>

namespace vgr::app {

namespace {

// The real-time priorities the soak asks for: above ordinary work, below the kernel's own; the
// tracker below the control thread, so that perception never delays a tick.
constexpr int kControlThreadPriority = 50;
constexpr int kTrackerThreadPriority = 40;
// The simulated camera and arm stand in for devices with processors of their own, which the
// load on this computer does not starve; below the runtime's threads, which they feed.
constexpr int kSimulatedDevicePriority = 30;

// Resident memory from /proc/self/statm, in MB.
double residentMb() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

struct MemorySample {
    double s;
    double mb;
};

// Least-squares slope of the samples from `fromS` on, in MB per hour.
double slopeMbPerHour(const std::vector<MemorySample>& samples, double fromS) {
    double n = 0, st = 0, sm = 0, stt = 0, stm = 0;
    for (const auto& x : samples) {
        if (x.s < fromS) continue;
        n += 1;
        st += x.s;
        sm += x.mb;
        stt += x.s * x.s;
        stm += x.s * x.mb;
    }
    const double d = n * stt - st * st;
    return n >= 2 && d > 0.0 ? 3600.0 * (n * stm - st * sm) / d : 0.0;
}

nlohmann::json spread(const LatencyHistogram& h, bool withMax = true) {
    nlohmann::json j = {
        {"p50", h.percentileMs(0.5)}, {"p99", h.percentileMs(0.99)}, {"count", h.count()}};
    if (withMax) j["max"] = h.maxMs();
    return j;
}

int fail(int code, const std::string& message) {
    std::fprintf(stderr, "vgr-operator: %s\n", message.c_str());
    return code;
}

}  // namespace

int runSoak(const AppOptions& options, const sim::Scene& scene, const CellFile& cellFile) {
    const double soakS = *options.soakS;
    sim::SimCell cell(scene, options.seed);
    auto config = makeCellConfiguration(options, cellFile, cell.robot()->capabilities());
    if (!config) return fail(kExitBadInput, config.error());
    const CellConfiguration& cfg = config.value();
    const std::string targetName =
        options.targetName.empty() ? scene.defaults.trackTarget : options.targetName;
    if (cell.truthAt(0.0).find(targetName) == nullptr)
        return fail(kExitBadInput, "scene '" + scene.name + "' names no track_target to soak on");

    if (Status s = cell.startRealtime(kSimulatedDevicePriority); !s)
        return fail(kExitDriverFailed, "simulated cell: " + s.message());
    std::shared_ptr<Robot> robot = cell.robot();
    if (cfg.cameraMount) robot = std::make_shared<CameraMountedRobot>(robot, *cfg.cameraMount);
    if (Status s = robot->connect(); !s) return fail(kExitDriverFailed, "robot: " + s.message());
    if (Status s = robot->setEnabled(true); !s)
        return fail(kExitDriverFailed, "robot: " + s.message());
    auto camera = cell.camera();
    if (Status s = camera->start(); !s) return fail(kExitDriverFailed, "camera: " + s.message());

    const RobotPort port = robotPort(robot, [&cell] { return cell.now(); });
    const RuntimeSettings settings = runtimeSettings(cfg);
    RealtimeRuntime runtime(camera->frames(), camera->intrinsics(), port, settings);
    runtime.setControlThreadPriority(kControlThreadPriority);
    runtime.setTrackerThreadPriority(kTrackerThreadPriority);
    runtime.start();
    std::printf(
        "soak: %s, %.0f s, control thread at %s, tracker thread at %s, simulated camera and "
        "arm at %s\n",
        scene.name.c_str(), soakS, runtime.schedulingNote().c_str(),
        runtime.trackerSchedulingNote().c_str(), cell.realtimeSchedulingNote().c_str());
    std::fflush(stdout);

    // The operator clicks the target once it is in view, and again whenever the session has
    // fallen back to idle or a fault (a re-pick is counted: a clean soak needs none).
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    std::vector<MemorySample> memory{{0.0, residentMb()}};
    int picks = 0;
    double lastPickS = -10.0, nextSampleS = 1.0, nextPrintS = 60.0;
    std::string lastStatus;
    while (elapsed() < soakS) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        const double t = elapsed();
        const auto snap = runtime.snapshot();
        const bool idle = snap->mode == OperatorMode::Idle || snap->mode == OperatorMode::Fault;
        if (idle && t - lastPickS > 3.0 && t > 0.5) {
            if (snap->mode == OperatorMode::Fault) lastStatus = snap->statusText;
            const sim::CellTruth truth = cell.truthAt(cell.now());
            if (const auto* target = truth.find(targetName))
                if (const auto px = cell.project(target->poseInBase.translation())) {
                    runtime.selectTarget(cv::Point2i(static_cast<int>(std::lround(px->x())),
                                                     static_cast<int>(std::lround(px->y()))));
                    ++picks;
                    lastPickS = t;
                }
        }
        if (t >= nextSampleS) {
            memory.push_back({t, residentMb()});
            nextSampleS += 1.0;
        }
        if (t >= nextPrintS) {
            std::printf("soak: %5.0f s  rss %.1f MB  mode %s\n", t, memory.back().mb,
                        toString(snap->mode));
            std::fflush(stdout);
            nextPrintS += 60.0;
        }
    }
    const auto finalSnapshot = runtime.snapshot();
    runtime.shutdown();
    camera->stop();
    cell.stopRealtime();
    memory.push_back({elapsed(), residentMb()});

    const RuntimeMeasurements& m = runtime.measurements();
    const double firstMinuteS = std::min(60.0, 0.25 * soakS);
    double afterFirstMinuteMb = memory.front().mb;
    for (const auto& x : memory)
        if (x.s <= firstMinuteS) afterFirstMinuteMb = x.mb;
    const double periodMs = 1000.0 / cfg.control.rateHz;
    const std::uint64_t captured = m.framesCaptured();
    const std::uint64_t delivered = m.framesDelivered();
    const std::uint64_t lost = m.framesLost();
    // Captures the simulated camera skipped because its rendering fell behind the frame rate: a
    // starved camera thread, not the runtime, and so not counted as lost.
    const std::uint64_t skipped = captured > delivered ? captured - delivered : 0;
    nlohmann::json report = {
        {"mode", "soak"},
        {"clock", "realtime"},
        {"scenario", scene.name},
        {"seed", options.seed},
        {"duration_s", memory.back().s},
        {"control_rate_hz", cfg.control.rateHz},
        {"control_thread", runtime.schedulingNote()},
        {"tracker_thread", runtime.trackerSchedulingNote()},
        {"simulated_devices", cell.realtimeSchedulingNote()},
        {"memory",
         {{"rss_start_mb", memory.front().mb},
          {"rss_after_first_minute_mb", afterFirstMinuteMb},
          {"rss_end_mb", memory.back().mb},
          {"growth_after_first_minute_mb", memory.back().mb - afterFirstMinuteMb},
          {"slope_mb_per_hour", slopeMbPerHour(memory, firstMinuteS)}}},
        {"frames",
         {{"captured", captured},
          {"skipped_by_camera", skipped},
          {"delivered", delivered},
          {"processed", m.framesProcessed},
          {"lost_by_runtime", lost}}},
        {"control",
         {{"ticks", m.controlTicks},
          {"frame_ticks", m.frameTicks},
          {"scheduled_ticks", m.controlTicks - m.frameTicks},
          {"expected_ticks", static_cast<std::uint64_t>(memory.back().s * cfg.control.rateHz)},
          {"late_ticks", m.lateTicks},
          {"late_means_ms", 0.5 * periodMs},
          {"jitter_ms", spread(m.tickLatenessMs)}}},
        {"latency_ms",
         {{"capture_to_first_command", spread(m.captureToCommandMs)},
          {"capture_to_tracker", spread(m.deliveryMs)},
          {"delivered_to_first_command", spread(m.deliveredToCommandMs)},
          {"processed_to_first_command", spread(m.processedToCommandMs)}}},
        {"perception_ms", spread(m.perceptionMs, false)},
        {"target_picks", picks},
        {"final_mode", toString(finalSnapshot->mode)},
        {"final_status", finalSnapshot->statusText}};
    if (!lastStatus.empty()) report["last_fault"] = lastStatus;
    // Each loss with what tells its cause (RealtimeRuntime.h, FrameLossEvent).
    nlohmann::json losses = nlohmann::json::array();
    for (const FrameLossEvent& e : m.lossEvents)
        losses.push_back({{"at_s", e.atS},
                          {"frames", e.frames},
                          {"previous_frame_ms", e.previousFrameMs},
                          {"idle_before_take_ms", e.idleBeforeTakeMs},
                          {"taken_frame_waited_ms", e.takenFrameWaitedMs}});
    report["frames"]["loss_events"] = losses;

    const auto& mem = report["memory"];
    std::printf(
        "soak: %.0f s on %s, control thread at %s, tracker thread at %s\n"
        "  memory      rss start %.1f MB, after the first minute %.1f MB, end %.1f MB; "
        "growth after the first minute %+.2f MB; slope %+.2f MB/h\n"
        "  frames      captured %llu (skipped by the camera %llu), delivered %llu, processed "
        "%llu, lost by the runtime %llu\n"
        "  control     ticks %llu (%llu of them on a finished frame), scheduled ones late by more "
        "than %.1f ms %llu; jitter p50 %.3f ms, p99 %.3f ms, max %.3f ms\n"
        "  latency     capture to first command p50 %.2f ms, p99 %.2f ms, max %.2f ms "
        "(capture to tracker p99 %.2f ms, tracker done to command p99 %.2f ms)\n"
        "  pipeline    delivered to first command p50 %.2f ms, p99 %.2f ms, max %.2f ms\n"
        "  perception  p50 %.2f ms, p99 %.2f ms\n"
        "  operator    %d target pick(s); final mode %s\n",
        memory.back().s, scene.name.c_str(), runtime.schedulingNote().c_str(),
        runtime.trackerSchedulingNote().c_str(), mem["rss_start_mb"].get<double>(),
        afterFirstMinuteMb, memory.back().mb, mem["growth_after_first_minute_mb"].get<double>(),
        mem["slope_mb_per_hour"].get<double>(), static_cast<unsigned long long>(captured),
        static_cast<unsigned long long>(skipped), static_cast<unsigned long long>(delivered),
        static_cast<unsigned long long>(m.framesProcessed), static_cast<unsigned long long>(lost),
        static_cast<unsigned long long>(m.controlTicks),
        static_cast<unsigned long long>(m.frameTicks), 0.5 * periodMs,
        static_cast<unsigned long long>(m.lateTicks), m.tickLatenessMs.percentileMs(0.5),
        m.tickLatenessMs.percentileMs(0.99), m.tickLatenessMs.maxMs(),
        m.captureToCommandMs.percentileMs(0.5), m.captureToCommandMs.percentileMs(0.99),
        m.captureToCommandMs.maxMs(), m.deliveryMs.percentileMs(0.99),
        m.processedToCommandMs.percentileMs(0.99), m.deliveredToCommandMs.percentileMs(0.5),
        m.deliveredToCommandMs.percentileMs(0.99), m.deliveredToCommandMs.maxMs(),
        m.perceptionMs.percentileMs(0.5), m.perceptionMs.percentileMs(0.99), picks,
        toString(finalSnapshot->mode));
    for (const FrameLossEvent& e : m.lossEvents)
        std::printf(
            "  lost        %llu frame(s) at %.1f s: the frame before took %.1f ms, then "
            "the tracker was idle %.1f ms; the frame it took had waited %.1f ms\n",
            static_cast<unsigned long long>(e.frames), e.atS, e.previousFrameMs, e.idleBeforeTakeMs,
            e.takenFrameWaitedMs);
    const std::string text = report.dump(2);
    if (!options.reportPath.empty()) {
        if (Status s = writeFileAtomically(options.reportPath, text + "\n"); !s)
            return fail(kExitOutputFailed, "--report: " + s.message());
    }
    std::printf("%s\n", text.c_str());
    return kExitFinished;
}

}  // namespace vgr::app
