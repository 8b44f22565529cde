#include "app/ClosedLoopRunner.h"

#include "app/CellConfiguration.h"
#include "app/ExitCode.h"
#include "app/RunRecording.h"
#include "app/RunReport.h"
#include "app/ScriptedOperator.h"
#include "app/StereoMatcherFocus.h"
#include "app/TruthMeasurement.h"
#include "core/runtime/CellLoop.h"
#include "drivers/CameraMountedRobot.h"
#include "drivers/DriverFactory.h"
#include "drivers/sim/SimCell.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <thread>

namespace vgr::app {

namespace {

constexpr double kEgmSamplePeriodS = 0.004;  // EGMActPose \SampleRate

int fail(int code, const std::string& message) {
    std::fprintf(stderr, "vgr-operator: %s\n", message.c_str());
    return code;
}

// The step test's shape from the command line: axis, amplitude (user units and internal ones),
// and how long the run lasts: 1 s of tracking, the stage's own settling, then the step is
// recorded for the rest of --duration (at least 3 s).
struct StepPlan {
    Axis axis = Axis::X;
    double amplitudeUser = 70.0;  // mm, or degrees for the angles
    double amplitude = 70.0;      // mm or rad
    double leadS = 0.0;
    double recordS = 0.0;
};

StepPlan planStep(const AppOptions& options, const CellConfiguration& cfg) {
    StepPlan p;
    p.axis = axisFromName(options.stepAxis).value_or(Axis::X);
    const bool rotational = !isLinear(p.axis);
    p.amplitudeUser = options.stepAmplitude.value_or(rotational ? 5.0 : 70.0);
    p.amplitude = rotational ? p.amplitudeUser * std::numbers::pi / 180.0 : p.amplitudeUser;
    p.leadS = 1.0 + cfg.control.stepSettleS;
    p.recordS = std::max(3.0, options.durationS - p.leadS);
    return p;
}

// Whether the run did what was asked, by the truth and the control stage's final state; the
// message says why not.
std::optional<std::string> unfinishedBecause(RunMode mode, const ControlStage& control,
                                             const RunReport& report, bool started) {
    if (!started) return "the task never started";
    const OperatorMode m = control.mode();
    if (m == OperatorMode::Fault || m == OperatorMode::TargetLost) {
        const std::string& status = control.statusText();
        return status.rfind("stopped", 0) == 0 ? status : "stopped: " + status;
    }
    if (mode != RunMode::Contour) return std::nullopt;
    const bool finished = m == OperatorMode::Idle;
    const auto distance = report.contourEndDistanceMm();
    char buf[160];
    if (finished && !report.contourReachedEnd()) {
        std::snprintf(buf, sizeof buf,
                      "the contour says it reached the end point, but the optical axis meets "
                      "the surface %.1f mm from it",
                      distance.value_or(std::nan("")));
        return std::string(buf);
    }
    if (!finished) return "the contour did not finish within --duration: " + control.statusText();
    return std::nullopt;
}

}  // namespace

int runClosedLoop(const AppOptions& options, const sim::Scene& scene, const CellFile& cellFile) {
    sim::SimCell cell(scene, options.seed);
    // The configuration: the cell file, and what the simulated arm reports of itself where the
    // file is silent (under --robot egm it is the arm the virtual controller plays).
    auto config = makeCellConfiguration(options, cellFile, cell.robot()->capabilities());
    if (!config) return fail(kExitBadInput, config.error());
    CellConfiguration& cfg = config.value();
    // Over EGM a command waits for the controller's next message before it reaches the arm:
    // half a sample period (4 ms) on average, on top of the arm's own latency.
    if (!options.robot.empty()) cfg.control.robotLatencyS += 0.5 * kEgmSamplePeriodS;

    const bool contourMode = options.mode == RunMode::Contour;
    const bool stepMode = options.mode == RunMode::Step;
    const std::string targetName =
        stepMode ? scene.defaults.stepTarget : scene.defaults.trackTarget;

    if (!contourMode && cell.truthAt(0.0).find(targetName) == nullptr)
        return fail(kExitBadInput, "scene '" + scene.name + "' names no " +
                                       (stepMode ? "step_target" : "track_target") + " to run on");
    if (contourMode && !scene.defaults.hasContour && !options.contourPx)
        return fail(
            kExitBadInput,
            "scene '" + scene.name + "' has no default contour points: give --contour X1,Y1:X2,Y2");
    auto camera = cell.camera();
    std::shared_ptr<Robot> robot = cell.robot();
    // With --robot the arm is outside this process (a controller over EGM): the run is real
    // time on the cell's clock, and the simulated camera renders from the pose it reports.
    // --realtime runs the in-process arm the same way, on its own thread: the like-for-like
    // baseline of an external robot's figures.
    const bool external = !options.robot.empty();
    const bool realtime = external || options.realtime;
    if (external) {
        auto external = makeRobot(
            options.robot, [&cell] { return cell.now(); }, cellFile.egm ? &*cellFile.egm : nullptr);
        if (!external) return fail(kExitBadInput, external.error());
        robot = external.value();
        const Pose initial = scene.robot.initialToolInBase;
        cell.followExternalTool([robot, initial](double t) {
            const RobotState s = robot->state();
            return s.linkHealthy ? extrapolatedToolPose(s, t, 0.05)
                                 : (s.timestampS > 0.0 ? s.toolInBase : initial);
        });
    }
    if (realtime) {
        if (Status s = cell.startRealtime(); !s)
            return fail(kExitDriverFailed, "simulated cell: " + s.message());
    }
    if (cfg.cameraMount) robot = std::make_shared<CameraMountedRobot>(robot, *cfg.cameraMount);
    if (Status s = robot->connect(); !s) return fail(kExitDriverFailed, "robot: " + s.message());
    if (Status s = robot->setEnabled(true); !s)
        return fail(kExitDriverFailed, "robot: " + s.message());
    if (external) {
        // The controller is the client: wait for its first messages.
        constexpr double kWaitForControllerS = 10.0;
        const double t0 = cell.now();
        while (!robot->state().linkHealthy || robot->state().mode == RobotMode::Fault) {
            if (cell.now() - t0 > kWaitForControllerS)
                return fail(kExitDriverFailed,
                            "robot: " + robot->describe() + ": no guidable controller within " +
                                std::to_string(static_cast<int>(kWaitForControllerS)) +
                                " s (is vgr-egm-sim or RAPID's EGMRunPose running?)");
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
    if (Status s = camera->start(); !s) return fail(kExitDriverFailed, "camera: " + s.message());

    // The same wiring of stages as the window's runtime; this runner owns only the clock (the
    // simulated one, or the steady clock's ticks in real time) and the scripted operator.
    const RobotPort port = robotPort(robot, [&cell] { return cell.now(); });
    RuntimeSettings settings = runtimeSettings(cfg);
    settings.startTrackingOnSelect = true;
    // The report reads the step run every tick: the snapshots follow the control rate.
    settings.snapshotRateHz = cfg.control.rateHz;
    CellLoop loop(camera->frames(), camera->intrinsics(), port, settings);
    const ControlStage& control = loop.controlStage();
    ScriptedOperator scriptedOperator(options, scene, targetName);

    std::optional<RunRecording> recorder;
    if (!options.recordDir.empty()) {
        recorder.emplace();
        const RecordedSession session = simulatedRunSession(options, scene, camera->intrinsics(),
                                                            realtime ? "realtime" : "lockstep");
        if (Status s = recorder->open(options.recordDir, session); !s)
            return fail(kExitBadInput, s.message());
    }

    RunReportInput reportInput{scene.name,
                               toString(options.mode),
                               cfg.gainsSource,
                               options.seed,
                               contourMode ? cfg.control.contourStandoffMm : cfg.control.standoffMm,
                               cfg.settleS};
    reportInput.tracksTarget = !contourMode;
    reportInput.clock = realtime ? "realtime" : "lockstep";
    RunReport report(reportInput);
    const double tickS = 1.0 / cfg.control.rateHz;
    const StepPlan step = planStep(options, cfg);
    const double durationS = stepMode ? step.leadS + step.recordS + 0.5 : options.durationS;

    bool stepStarted = false;
    double startedAtS = 0.0;
    std::optional<ContourPath> contourPath;
    std::optional<TruePath> truePath;  // what the report judges the travel against
    std::vector<ResponseSample> stepTruth;
    double stepT0 = -1.0;
    int frames = 0;
    const auto ticks = static_cast<long>(std::llround(durationS / tickS));
    loop.sampleRobot();  // the pose the first frame was taken from

    // Real time: ticks on the steady clock from here; frames are taken from the camera's mailbox.
    const auto wallStart = std::chrono::steady_clock::now();
    const double clockStart = realtime ? cell.now() : 0.0;
    std::uint64_t seenFrame = 0;
    std::vector<std::shared_ptr<const Frame>> delivered;
    LatencyHistogram captureToCommand;
    double lastCommandedCaptureS = -1.0, newestCaptureS = -1.0;

    for (long k = 1; k <= ticks; ++k) {
        double now = static_cast<double>(k) * tickS;
        if (realtime) {
            std::this_thread::sleep_until(
                wallStart + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(now)));
            delivered.clear();
            auto [frame, version] = camera->frames().latestWithVersion();
            if (frame && version != seenFrame) delivered.push_back(frame);
            seenFrame = version;
        } else {
            delivered = cell.advanceTo(now);
        }
        const RobotSample sample = loop.sampleRobot();
        now = sample.nowS;

        for (const auto& frame : delivered) {
            ++frames;
            const auto truth = cell.truthOfFrame(frame->sequence);
            if (Status s = scriptedOperator.beforeFrame(cell, truth ? &*truth : nullptr, loop); !s)
                return fail(kExitBadInput, s.message());
            const bool wasStarted = scriptedOperator.started();
            const TrackingResult result = loop.processFrame(*frame);
            focusStereoMatcher(*camera, result.observation.get(), camera->intrinsics());
            newestCaptureS = frame->timestampS;
            auto go = scriptedOperator.afterFrame(result, loop);
            if (!go) return fail(kExitStopped, go.error());
            if (go.value()) {
                startedAtS = now;
                if (contourMode) {
                    contourPath = result.contourPath;
                    if (truth) truePath = truePathOf(cell, *truth, contourPath->pixels);
                    if (truePath)
                        report.setContourPicks(contourPath->startMm, contourPath->endMm,
                                               truePath->startMm, truePath->endMm);
                }
            }

            if (wasStarted && truth) {
                if (contourMode) {
                    // The travel's figures: the approach and the settle over the end point are
                    // not travel, but the settle still tells where the run ended.
                    const bool running = control.mode() == OperatorMode::ContourRunning;
                    const bool settled = control.mode() == OperatorMode::Idle;
                    if (running || settled) {
                        ContourFrame f;
                        f.truth = &*truth;
                        f.startMm = truePath ? truePath->startMm : contourPath->startMm;
                        f.endMm = truePath ? truePath->endMm : contourPath->endMm;
                        if (const auto surface = surfaceUnderAxis(*truth)) {
                            f.trueRangeMm = surface->rangeMm;
                            f.trueTiltRad = surface->tiltRad;
                        }
                        f.perceptionMs = result.perceptionMs;
                        f.travelling = running && !control.contourSettling();
                        report.addContourFrame(f);
                    }
                } else {
                    TrackedFrame f;
                    f.observation = result.observation.get();
                    f.truth = &*truth;
                    f.targetName = targetName;
                    f.perceptionMs = result.perceptionMs;
                    f.pastSettle = !stepMode && now - startedAtS >= cfg.settleS;
                    f.followingPrediction = control.followingPrediction();
                    f.centreXMm = control.trackingCentreXMm();
                    f.trueVisibleFraction = trueVisibleFraction(cell, *truth, targetName);
                    report.addFrame(f);
                }
                if (stepMode && stepT0 >= 0.0) {
                    if (const auto offset = targetOffsetOnAxis(*truth, targetName, step.axis,
                                                               control.defaultSetpoints()))
                        stepTruth.push_back({frame->timestampS - stepT0, step.amplitude, *offset});
                }
            }
            if (recorder) {
                if (Status s = recorder->addFrame(*frame, *result.observation,
                                                  truth ? &*truth : nullptr, targetName);
                    !s)
                    return fail(kExitOutputFailed, s.message());
            }
        }

        const bool started = scriptedOperator.started();
        if (stepMode && started && !stepStarted && now - startedAtS >= 1.0) {
            loop.startStepTest(step.axis, step.amplitude, step.recordS);
            stepStarted = true;
        }

        const ControlOutput out = loop.controlTick(sample);
        if (stepT0 < 0.0 && control.stepStartTime()) stepT0 = *control.stepStartTime();
        // The first command computed from a frame: capture to command on the run's clock.
        if (out.command && newestCaptureS > lastCommandedCaptureS) {
            lastCommandedCaptureS = newestCaptureS;
            captureToCommand.record(1000.0 * (now - newestCaptureS));
        }
        if (recorder) {
            if (Status s = recorder->addTick(now, sample.state, control, out); !s)
                return fail(kExitOutputFailed, s.message());
        }
        if (contourMode && started && control.mode() == OperatorMode::Idle) break;
        if (stepMode && stepStarted && control.stepRun() && control.stepRun()->complete) break;
    }

    report.setDuration(cell.now() - clockStart, frames);
    report.setSafety(control.clampedCommands(), control.watchdogHolds(),
                     robot->state().clampedCommands);
    report.setFinalStatus(control.statusText());
    report.setCaptureToCommand(captureToCommand);
    std::optional<std::string> unfinished =
        unfinishedBecause(options.mode, control, report, scriptedOperator.started());
    if (stepMode) {
        const auto run = control.stepRun();
        if (run && run->complete)
            report.setStep(options.stepAxis, step.amplitudeUser,
                           computeStepMetrics(stepTruth, 0.0, step.amplitude), run->metrics);
        else if (!unfinished)
            unfinished = "the step test did not complete: " + control.statusText();
    }
    robot->stopNow();
    camera->stop();
    if (recorder) {
        if (Status s = recorder->close(); !s) return fail(kExitOutputFailed, s.message());
    }

    const std::string text = report.toJson();
    if (!options.reportPath.empty()) {
        const Status s = writeFileAtomically(options.reportPath, text + "\n");
        if (!s) return fail(kExitOutputFailed, "--report: " + s.message());
    }
    std::printf("%s\n", text.c_str());
    if (unfinished) return fail(kExitStopped, *unfinished);
    return kExitFinished;
}

}  // namespace vgr::app
