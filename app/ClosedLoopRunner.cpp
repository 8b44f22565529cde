#include "app/ClosedLoopRunner.h"

#include "app/CellConfiguration.h"
#include "app/RunReport.h"
#include "core/recording/RecordingWriter.h"
#include "core/runtime/ControlStage.h"
#include "core/runtime/TrackingStage.h"
#include "drivers/DriverFactory.h"
#include "drivers/sim/SimCell.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <optional>
#include <thread>

namespace vgr::app {

namespace {

using nlohmann::json;

int fail(int code, const std::string& message) {
    std::fprintf(stderr, "vgr-operator: %s\n", message.c_str());
    return code;
}

// An operator clicks a target that is in the clear: no nearer object over it in the image
// (bounding circles of the top faces, in the camera frame).
bool clearOfNearerObjects(const sim::CellTruth& truth, const sim::ObjectTruth& target) {
    const Pose baseInCamera = truth.cameraInBase.inverse();
    const Eigen::Vector3d t = baseInCamera * target.poseInBase.translation();
    if (t.z() <= 0.0) return false;
    const double rt = 0.5 * target.sizeMm.head<2>().norm() / t.z();
    for (const auto& o : truth.objects) {
        if (o.name == target.name) continue;
        const Eigen::Vector3d q = baseInCamera * o.poseInBase.translation();
        if (q.z() <= 0.0 || q.z() >= t.z() - 10.0) continue;  // not nearer the camera
        const double ro = 0.5 * o.sizeMm.head<2>().norm() / q.z();
        if ((q.head<2>() / q.z() - t.head<2>() / t.z()).norm() < rt + ro) return false;
    }
    return true;
}

std::optional<cv::Point2i> pixelOf(const sim::SimCell& cell, const Eigen::Vector3d& p) {
    const auto px = cell.project(p);
    if (!px) return std::nullopt;
    return cv::Point2i(static_cast<int>(std::lround(px->x())),
                       static_cast<int>(std::lround(px->y())));
}

constexpr double kEgmSamplePeriodS = 0.004;  // EGMActPose \SampleRate

json toJson(const Vector6d& v) { return json{v[0], v[1], v[2], v[3], v[4], v[5]}; }
json toJson(const Eigen::Vector3d& v) { return json{v.x(), v.y(), v.z()}; }

json telemetryLine(double t, const RobotState& robot, const ControlStage& control,
                   const ControlOutput& out) {
    json line{{"type", "tick"},
              {"t_s", t},
              {"mode", toString(control.mode())},
              {"tool", toJson(poseToVector(robot.toolInBase))},
              {"stop", out.stopRobot}};
    if (out.command) line["command"] = toJson(poseToVector(out.command->targetToolInBase));
    // What the servo saw and did: the axes it regulates (tool frame), its loops' twist (tool
    // frame) and the target-velocity feed-forward (base frame), to explain a run afterwards.
    if (control.mode() == OperatorMode::Tracking ||
        control.mode() == OperatorMode::ContourApproach ||
        control.mode() == OperatorMode::ContourRunning) {
        const PoseServo& servo = control.servo();
        line["servo_measured"] = toJson(servo.measured());
        line["servo_loops"] = toJson(servo.loopOutput());
        line["servo_feed_forward"] = toJson(servo.feedForward());
        Vector6d integral;
        for (Axis a : kAllAxes) integral[static_cast<int>(a)] = servo.controller(a).integral();
        line["servo_integral"] = toJson(integral);
    }
    if (const unsigned reasons = control.limiter().lastReasons(); reasons != 0 && out.command) {
        json limited = json::array();
        for (int r = 0; r < kLimitReasonCount; ++r)
            if (reasons & (1u << r)) limited.push_back(toString(static_cast<LimitReason>(r)));
        line["limited_by"] = limited;
    }
    return line;
}

}  // namespace

int runClosedLoop(const AppOptions& options, const sim::Scene& scene) {
    auto config = makeCellConfiguration(options, scene);
    if (!config) return fail(2, config.error());
    CellConfiguration& cfg = config.value();
    // Over EGM a command waits for the controller's next message before it reaches the arm:
    // half a sample period (4 ms) on average, on top of the arm's own latency.
    if (!options.robot.empty()) cfg.control.robotLatencyS += 0.5 * kEgmSamplePeriodS;

    sim::SimCell cell(scene, options.seed);
    auto camera = cell.camera();
    std::shared_ptr<Robot> robot = cell.robot();
    // With --robot the arm is outside this process (a controller over EGM): the run is real
    // time on the cell's clock, and the simulated camera renders from the pose it reports.
    const bool realtime = !options.robot.empty();
    if (realtime) {
        auto external = makeRobot(options.robot, [&cell] { return cell.now(); });
        if (!external) return fail(2, external.error());
        robot = external.value();
        const Pose initial = scene.robot.initialToolInBase;
        cell.followExternalTool([robot, initial](double t) {
            const RobotState s = robot->state();
            return s.linkHealthy ? extrapolatedToolPose(s, t, 0.05)
                                 : (s.timestampS > 0.0 ? s.toolInBase : initial);
        });
        if (Status s = cell.startRealtime(); !s) return fail(3, "simulated cell: " + s.message());
    }
    if (Status s = robot->connect(); !s) return fail(3, "robot: " + s.message());
    if (Status s = robot->setEnabled(true); !s) return fail(3, "robot: " + s.message());
    if (realtime) {
        // The controller is the client: wait for its first messages.
        constexpr double kWaitForControllerS = 10.0;
        const double t0 = cell.now();
        while (!robot->state().linkHealthy || robot->state().mode == RobotMode::Fault) {
            if (cell.now() - t0 > kWaitForControllerS)
                return fail(3, "robot: " + robot->describe() + ": no guidable controller within " +
                                   std::to_string(static_cast<int>(kWaitForControllerS)) +
                                   " s (is vgr-egm-sim or RAPID's EGMRunPose running?)");
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
    if (Status s = camera->start(); !s) return fail(3, "camera: " + s.message());

    PoseHistory cameraPoses;
    TrackingStage tracking(cfg.perception, cameraPoses);
    ControlStage control(cfg.gains, cfg.limits, cfg.control, cameraPoses);
    tracking.setContourPreview(cfg.control.contourSpeedMmS * cfg.contourPreviewS,
                               camera->intrinsics().fx);

    const bool contourMode = options.mode == RunMode::Contour;
    const bool stepMode = options.mode == RunMode::Step;
    const std::string targetName =
        stepMode ? scene.defaults.stepTarget : scene.defaults.trackTarget;
    if (!contourMode && cell.truthAt(0.0).find(targetName) == nullptr)
        return fail(2, "scene '" + scene.name + "' names no " +
                           (stepMode ? "step_target" : "track_target") + " to run on");
    if (contourMode && !scene.defaults.hasContour && !options.contourPx)
        return fail(2, "scene '" + scene.name +
                           "' has no default contour points: give --contour X1,Y1:X2,Y2");

    std::optional<RecordingWriter> recorder;
    if (!options.recordDir.empty()) {
        recorder.emplace();
        json session{{"application", "vgr-operator " VGR_VERSION},
                     {"scenario", scene.name},
                     {"mode", toString(options.mode)},
                     {"seed", options.seed},
                     {"camera", cameraJson(scene)}};
        if (Status s = recorder->open(options.recordDir, session.dump(2)); !s)
            return fail(2, "--record: " + s.message());
    }

    RunReport report(RunReportInput{
        scene.name, toString(options.mode), options.gains, options.seed,
        contourMode ? cfg.control.contourStandoffMm : cfg.control.standoffMm, cfg.settleS});
    const double tickS = 1.0 / cfg.control.rateHz;
    const Axis stepAxis = axisFromName(options.stepAxis).value_or(Axis::X);
    const bool stepRotational = !isLinear(stepAxis);
    const double stepAmplitudeUser = options.stepAmplitude.value_or(stepRotational ? 5.0 : 70.0);
    const double stepAmplitude =
        stepRotational ? stepAmplitudeUser * std::numbers::pi / 180.0 : stepAmplitudeUser;
    // Step mode: 1 s of tracking, the stage's own settling, then the step is recorded for the
    // rest of --duration (at least 3 s).
    const double stepLeadS = 1.0 + cfg.control.stepSettleS;
    const double stepRecordS = std::max(3.0, options.durationS - stepLeadS);
    const double durationS = stepMode ? stepLeadS + stepRecordS + 0.5 : options.durationS;

    bool selected = false, started = false, stepStarted = false, contourRequested = false;
    int selectAttempts = 0;
    double startedAtS = 0.0;
    std::string lastProblem;
    std::shared_ptr<const TargetObservation> observation;
    std::optional<ContourPath> contourPath;
    std::vector<ResponseSample> stepTruth;
    double stepT0 = -1.0;
    int frames = 0;
    const auto ticks = static_cast<long>(std::llround(durationS / tickS));
    {
        const RobotState initial = robot->state();
        cameraPoses.push(initial.timestampS, initial.toolInBase);
    }
    // Real time: ticks on the steady clock from here; frames are taken from the camera's mailbox.
    const auto wallStart = std::chrono::steady_clock::now();
    const double clockStart = realtime ? cell.now() : 0.0;
    std::uint64_t seenFrame = 0;
    std::vector<std::shared_ptr<const Frame>> delivered;

    for (long k = 1; k <= ticks; ++k) {
        double now = static_cast<double>(k) * tickS;
        if (realtime) {
            std::this_thread::sleep_until(
                wallStart + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(now)));
            now = cell.now();
            delivered.clear();
            auto [frame, version] = camera->frames().latestWithVersion();
            if (frame && version != seenFrame) delivered.push_back(frame);
            seenFrame = version;
        } else {
            delivered = cell.advanceTo(now);
        }
        const RobotState state = robot->state();
        cameraPoses.push(state.timestampS, state.toolInBase);

        for (const auto& frame : delivered) {
            ++frames;
            const auto truth = cell.truthOfFrame(frame->sequence);
            if (!selected && !contourMode && truth) {
                const sim::ObjectTruth* t = truth->find(targetName);
                const bool clear = t != nullptr && clearOfNearerObjects(*truth, *t);
                if (auto px = clear ? pixelOf(cell, t->poseInBase.translation()) : std::nullopt) {
                    tracking.requestSelect(*px);
                    selected = true;
                    ++selectAttempts;
                }
            }
            if (contourMode && !contourRequested) {
                ContourPoints points;
                points.hasEnd = true;
                if (options.contourPx) {
                    points.startPx = {options.contourPx->x1, options.contourPx->y1};
                    points.endPx = {options.contourPx->x2, options.contourPx->y2};
                } else {
                    const auto a = pixelOf(cell, scene.defaults.contourStartMm);
                    const auto b = pixelOf(cell, scene.defaults.contourEndMm);
                    if (!a || !b)
                        return fail(2, "scene '" + scene.name +
                                           "': the contour start or end is not in view at start");
                    points.startPx = *a;
                    points.endPx = *b;
                }
                tracking.requestContour(points);
                contourRequested = true;
            }

            TrackingResult result = tracking.process(*frame);
            observation = result.observation;
            if (!result.problem.empty()) lastProblem = result.problem;
            if (result.contourPath) {
                contourPath = result.contourPath;
                control.startContour(*contourPath, state, now);
                started = true;
                startedAtS = now;
            }
            if (!started && !contourMode && selected) {
                if (observation->status == TargetStatus::Locked) {
                    control.startTracking(state, now);
                    started = true;
                    startedAtS = now;
                } else if (selectAttempts < 5) {
                    selected = false;  // try the selection again on the next frame
                } else {
                    return fail(5, "could not select '" + targetName + "': " + lastProblem);
                }
            }
            if (contourMode && contourRequested && !started && !result.contourPath) {
                if (++selectAttempts >= 5)
                    return fail(5, lastProblem.empty() ? "contour points could not be measured"
                                                       : lastProblem);
                contourRequested = false;  // measure the points again on the next frame
            }

            if (started && truth) {
                const bool pastSettle = now - startedAtS >= cfg.settleS;
                if (contourMode) {
                    // The travel's figures: the settle over the end point is not travel.
                    if (control.mode() == OperatorMode::ContourRunning &&
                        !control.contourSettling()) {
                        std::optional<double> range, tilt;
                        if (truth->centreDepthMm > 0.0) {
                            range = truth->centreDepthMm;
                            tilt =
                                std::acos(std::clamp(-truth->centreNormalInCamera.z(), -1.0, 1.0));
                        }
                        report.addContourFrame(*truth, contourPath->startMm, contourPath->endMm,
                                               range, tilt);
                    }
                } else {
                    report.addFrame(*observation, *truth, targetName, result.perceptionMs,
                                    pastSettle && !stepMode);
                }
                if (stepMode && stepT0 >= 0.0) {
                    const sim::ObjectTruth* t = truth->find(targetName);
                    const Pose inCamera = truth->cameraInBase.inverse() * t->poseInBase;
                    double measured = 0.0;
                    if (stepRotational) {
                        measured =
                            rpyFromRotation(inCamera.linear())[static_cast<int>(stepAxis) - 3];
                    } else {
                        measured = inCamera.translation()[static_cast<int>(stepAxis)];
                        if (stepAxis == Axis::Z) measured -= cfg.control.standoffMm;
                    }
                    stepTruth.push_back({frame->timestampS - stepT0, stepAmplitude, measured});
                }
            }
            if (recorder) {
                Status s = recorder->writeFrame(*frame);
                if (s) {
                    json line{{"type", "frame"},
                              {"sequence", frame->sequence},
                              {"t_s", frame->timestampS},
                              {"status", toString(observation->status)},
                              {"reason", observation->reason}};
                    if (observation->hasPose()) {
                        const Eigen::Vector3d p = observation->pose.translation();
                        line["target_in_camera_mm"] = toJson(p);
                        line["visible_area_ratio"] = observation->quality.visibleAreaRatio;
                        line["trusted"] = observation->quality.trusted;
                        line["target_yaw_deg"] = observation->yawRad * 180.0 / std::numbers::pi;
                        line["target_velocity_mm_s"] =
                            toJson(observation->velocityMmS);  // camera axes
                        line["target_acceleration_mm_s2"] = toJson(observation->accelerationMmS2);
                    }
                    if (truth) {
                        if (const sim::ObjectTruth* t = truth->find(targetName)) {
                            const Eigen::Vector3d p =
                                truth->cameraInBase.inverse() * t->poseInBase.translation();
                            line["truth_in_camera_mm"] = toJson(p);
                            const Eigen::Vector3d axis = truth->cameraInBase.linear().transpose() *
                                                         t->poseInBase.linear().col(0);
                            line["truth_yaw_deg"] =
                                std::atan2(axis.y(), axis.x()) * 180.0 / std::numbers::pi;
                            line["truth_velocity_mm_s"] =  // camera axes
                                toJson(Eigen::Vector3d(truth->cameraInBase.linear().transpose() *
                                                       t->velocityMmS));
                        }
                    }
                    s = recorder->appendTelemetry(line.dump());
                }
                if (!s) return fail(4, "--record: " + s.message());
            }
        }

        if (stepMode && started && !stepStarted && now - startedAtS >= 1.0) {
            control.startStepTest(stepAxis, stepAmplitude, stepRecordS, state, now);
            stepStarted = true;
        }

        const ControlOutput out = control.tick(now, state, observation);
        if (stepT0 < 0.0 && control.stepStartTime()) stepT0 = *control.stepStartTime();
        if (out.stopRobot) robot->stopNow();
        if (out.command) robot->send(*out.command);
        control.refreshSnapshots(now);
        if (recorder) {
            if (Status s =
                    recorder->appendTelemetry(telemetryLine(now, state, control, out).dump());
                !s)
                return fail(4, "--record: " + s.message());
        }
        if (contourMode && started && control.mode() == OperatorMode::Idle) break;
        if (stepMode && stepStarted && control.stepRun() && control.stepRun()->complete) break;
    }

    report.setDuration(cell.now() - clockStart, frames);
    report.setSafety(control.clampedCommands(), control.watchdogHolds(),
                     robot->state().clampedCommands);
    report.setFinalStatus(control.statusText());
    if (contourMode) report.setPathEnd(control.lastGuidance().reachedEnd);
    if (stepMode) {
        const auto run = control.stepRun();
        if (!run || !run->complete)
            return fail(5, "the step test did not complete: " + control.statusText());
        report.setStep(options.stepAxis, stepAmplitudeUser,
                       computeStepMetrics(stepTruth, 0.0, stepAmplitude), run->metrics);
    }
    robot->stopNow();
    camera->stop();
    if (recorder)
        recorder->close(json{
            {"scenario", scene.name},
            {"frames", frames},
            {"camera", cameraJson(scene)},
            {"complete",
             true}}.dump(2));

    const std::string text = report.toJson();
    if (!options.reportPath.empty()) {
        const Status s = writeFileAtomically(options.reportPath, text + "\n");
        if (!s) return fail(4, "--report: " + s.message());
    }
    std::printf("%s\n", text.c_str());
    return 0;
}

}  // namespace vgr::app
