#include "core/runtime/RealtimeRuntime.h"

#include "core/runtime/RunStatistics.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

namespace vgr {

namespace {

constexpr auto kWakeUp = std::chrono::milliseconds(50);

// SCHED_FIFO at `priority` for `thread`, where the user has the right to it; the answer says
// what the thread got, and how to grant the right when it was refused.
std::string raiseToRealtimePriority(std::thread& thread, int priority) {
    if (priority <= 0) return "normal priority";
    sched_param param{};
    param.sched_priority = std::clamp(priority, sched_get_priority_min(SCHED_FIFO),
                                      sched_get_priority_max(SCHED_FIFO));
    const int error = pthread_setschedparam(thread.native_handle(), SCHED_FIFO, &param);
    if (error == 0) return "real-time priority " + std::to_string(param.sched_priority);
    return "normal priority: real-time priority " + std::to_string(param.sched_priority) +
           " refused (" + std::strerror(error) +
           "); grant it with an 'rtprio' line in /etc/security/limits.conf (README)";
}

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

RealtimeRuntime::RealtimeRuntime(Mailbox<Frame>& frames, Intrinsics intrinsics, RobotPort robot,
                                 RuntimeSettings settings)
    : frames_(frames),
      intrinsics_(intrinsics),
      robot_(std::move(robot)),
      settings_(std::move(settings)),
      tracking_(settings_.perception, cameraPoses_),
      control_(settings_.gains, settings_.limits, settings_.control, cameraPoses_),
      gainsCopy_(settings_.gains),
      startOnSelect_(settings_.startTrackingOnSelect),
      // Ticks per second over the last second: deadline pacing runs a few ticks back to back
      // after a stall, whose inverted periods would read as thousands of hertz.
      loopRate_(1.0, static_cast<std::size_t>(4.0 * settings_.control.rateHz) + 16) {
    actions_.reserve(16);
    pendingActions_.reserve(16);
    tracking_.setIntrinsics(intrinsics_);
    tracking_.setContourPreview(settings_.control.contourSpeedMmS * settings_.contourPreviewS);
    snapshots_.publish(std::make_shared<const SessionSnapshot>());
}

RealtimeRuntime::~RealtimeRuntime() { shutdown(); }

void RealtimeRuntime::start() {
    if (trackerThread_.joinable()) return;
    quit_ = false;
    trackerThread_ = std::thread([this] { trackerLoop(); });
    controlThread_ = std::thread([this] { controlLoop(); });
    schedulingNote_ = raiseToRealtimePriority(controlThread_, settings_.controlThreadPriority);
}

void RealtimeRuntime::shutdown() {
    if (!trackerThread_.joinable() && !controlThread_.joinable()) return;
    if (robot_.stopNow) robot_.stopNow();
    quit_ = true;  // both loops wake within kWakeUp or one control period
    if (trackerThread_.joinable()) trackerThread_.join();
    if (controlThread_.joinable()) controlThread_.join();
}

std::shared_ptr<const SessionSnapshot> RealtimeRuntime::snapshot() const {
    return snapshots_.latest();
}

void RealtimeRuntime::post(Action action) {
    std::lock_guard lock(actionMutex_);
    actions_.push_back(std::move(action));
}

void RealtimeRuntime::selectTarget(cv::Point2i pixel) {
    {
        std::lock_guard lock(contourMutex_);
        contourPoints_.reset();
        contourPath_.reset();
        trackerProblem_.clear();
    }
    pendingStartOnContour_ = false;
    tracking_.requestSelect(pixel);
    pendingStartOnLock_ = startOnSelect_.load();
}

// Tracking starts on the first Locked observation after this call, so a Start right after a
// click waits for the selection instead of starting on a stale or missing target.
void RealtimeRuntime::startTracking() { pendingStartOnLock_ = true; }

void RealtimeRuntime::setContourPoints(const ContourPoints& points) {
    {
        std::lock_guard lock(contourMutex_);
        contourPoints_ = points;
        contourPath_.reset();
        trackerProblem_.clear();
    }
    pendingStartOnContour_ = false;  // a Start before a re-pick was for the old path
    if (points.hasEnd) tracking_.requestContour(points);
}

// The tracker thread measures the picked points on its next frame: a Start pressed in between
// waits for that measurement (the contour starts as soon as the path has depth) instead of
// refusing the operator; a pick that cannot be measured says why.
void RealtimeRuntime::startContour() {
    std::optional<ContourPath> path;
    bool waiting = false;
    std::string problem;
    {
        std::lock_guard lock(contourMutex_);
        path = contourPath_;
        waiting = contourPoints_ && contourPoints_->hasEnd && trackerProblem_.empty();
        problem = trackerProblem_;
    }
    if (path)
        post(StartContour{*path});
    else if (waiting)
        pendingStartOnContour_ = true;
    else
        post(FaultRequest{problem.empty()
                              ? "contour: pick a start and an end point with depth first"
                              : problem});  // the tracker's problems name the contour
}

void RealtimeRuntime::startStepTest(Axis axis, double amplitude, double durationS) {
    post(StepRequest{axis, amplitude, durationS});
}

void RealtimeRuntime::startAutotune(Axis axis) { post(AutotuneRequest{axis}); }

void RealtimeRuntime::startCalibrationMoves(std::shared_ptr<const calib::HandEyePosePlan> plan) {
    pendingStartOnLock_ = false;
    pendingStartOnContour_ = false;
    if (plan) post(CalibrationMovesRequest{std::move(plan)});
}

void RealtimeRuntime::calibrationSampleTaken() { post(CalibrationSampleTaken{}); }

void RealtimeRuntime::stop() {
    // Straight to the robot from the caller's thread, and the controller stops on its next tick.
    if (robot_.stopNow) robot_.stopNow();
    stopRequested_ = true;
    pendingStartOnLock_ = false;
    pendingStartOnContour_ = false;
}

GainProfile RealtimeRuntime::gains() const {
    std::lock_guard lock(gainsMutex_);
    return gainsCopy_;
}

void RealtimeRuntime::setGains(const GainProfile& profile) {
    {
        std::lock_guard lock(gainsMutex_);
        gainsCopy_ = profile;
    }
    post(GainsRequest{profile});
}

void RealtimeRuntime::dragHandTarget(cv::Point2i pixel) {
    if (handTargetDragger_) handTargetDragger_(pixel);
}

void RealtimeRuntime::trackerLoop() {
    std::uint64_t seen = 0;
    while (!quit_) {
        auto [frame, version] = frames_.waitNewer(seen, kWakeUp);
        if (quit_) break;
        if (!frame || version == seen) continue;
        seen = version;
        trackFrame(*frame);
    }
}

void RealtimeRuntime::trackFrame(const Frame& frame) {
    RuntimeMeasurements& m = measured_;
    if (robot_.clock) m.deliveryMs.record(1000.0 * (robot_.clock() - frame.timestampS));
    if (m.firstFrameSequence == 0) m.firstFrameSequence = frame.sequence;
    m.lastFrameSequence = frame.sequence;
    ++m.framesProcessed;
    TrackingResult result = tracking_.process(frame);
    if (result.perceptionMs) m.perceptionMs.record(*result.perceptionMs);
    observations_.publish(result.observation);
    // Smoothed figures for the status bar.
    if (lastFrameS_ >= 0.0 && frame.timestampS > lastFrameS_) {
        const double fps = 1.0 / (frame.timestampS - lastFrameS_);
        cameraFps_ = 0.9 * cameraFps_.load() + 0.1 * fps;
    }
    lastFrameS_ = frame.timestampS;
    if (result.perceptionMs)
        perceptionMs_ = 0.9 * perceptionMs_.load() + 0.1 * *result.perceptionMs;
    if (result.contourPath || !result.problem.empty()) {
        std::lock_guard lock(contourMutex_);
        // A contour result for points the operator has since re-picked (the frame was in work
        // when the new click came) is neither the path nor its problem: the next frame measures
        // the new points.
        if (result.contourRequest && result.contourRequest != contourPoints_) {
            result.contourPath.reset();
            result.problem.clear();
        } else {
            if (result.contourPath) contourPath_ = result.contourPath;
            trackerProblem_ = result.problem;
        }
    }
    if (result.contourPath && pendingStartOnContour_.exchange(false))
        post(StartContour{*result.contourPath});
    if (!result.problem.empty() && pendingStartOnContour_.exchange(false))
        post(FaultRequest{result.problem});
    if (pendingStartOnLock_ && result.observation->status == TargetStatus::Locked) {
        pendingStartOnLock_ = false;
        post(StartTracking{});
    }
}

void RealtimeRuntime::stepLockstep(double wallS) {
    if (trackerThread_.joinable()) return;  // the threads run: they do this themselves
    const auto [frame, version] = frames_.latestWithVersion();
    if (frame && version != lockstepFrameSeen_) {
        lockstepFrameSeen_ = version;
        trackFrame(*frame);
    }
    controlTick(wallS);
}

void RealtimeRuntime::apply(const Action& action, const RobotState& robot, double nowS) {
    const bool starts = !std::holds_alternative<GainsRequest>(action) &&
                        !std::holds_alternative<FaultRequest>(action) &&
                        !std::holds_alternative<CalibrationSampleTaken>(action);
    if (starts && robot_.enable) {
        if (Status s = robot_.enable(); !s) {
            control_.operatorStop("robot: " + s.message());
            return;
        }
    }
    std::visit(Overloaded{
                   [&](const StartTracking&) { control_.startTracking(robot, nowS); },
                   [&](const StartContour& a) { control_.startContour(a.path, robot, nowS); },
                   [&](const StepRequest& a) {
                       control_.startStepTest(a.axis, a.amplitude, a.durationS, robot, nowS);
                   },
                   [&](const AutotuneRequest& a) { control_.startAutotune(a.axis, robot, nowS); },
                   [&](const GainsRequest& a) { control_.setGains(a.gains); },
                   [&](const FaultRequest& a) { control_.operatorStop(a.why); },
                   [&](const CalibrationMovesRequest& a) {
                       control_.startCalibrationMoves(a.plan, robot, nowS);
                   },
                   [&](const CalibrationSampleTaken&) { control_.calibrationSampleTaken(nowS); },
               },
               action);
}

void RealtimeRuntime::controlLoop() {
    using Clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / settings_.control.rateHz));
    auto next = Clock::now();
    const auto wallEpoch = Clock::now();
    const double periodMs = 1000.0 / settings_.control.rateHz;
    while (!quit_) {
        const double lateMs =
            std::chrono::duration<double, std::milli>(Clock::now() - next).count();
        measured_.tickLatenessMs.record(lateMs);
        if (lateMs > 0.5 * periodMs) ++measured_.lateTicks;
        controlTick(std::chrono::duration<double>(Clock::now() - wallEpoch).count());
        next += period;
        const auto nowWall = Clock::now();
        if (next < nowWall - 5 * period) next = nowWall;  // fell far behind: do not burst
        std::this_thread::sleep_until(next);
    }
}

void RealtimeRuntime::controlTick(double wallS) {
    const RobotState robot = robot_.state();
    const double nowS = robot_.clock();  // after the state, so its stamp is not in the future
    cameraPoses_.push(robot.timestampS, robot.toolInBase);

    if (stopRequested_.exchange(false)) control_.operatorStop();
    {
        std::lock_guard lock(actionMutex_);
        pendingActions_.swap(actions_);
    }
    for (const Action& a : pendingActions_) apply(a, robot, nowS);
    pendingActions_.clear();

    const auto observation = observations_.latest();
    const ControlOutput out = control_.tick(nowS, robot, observation);
    if (out.stopRobot) robot_.stopNow();
    if (out.command) {
        robot_.send(*out.command);
        if (observation) {
            latencyMs_ = 0.9 * latencyMs_ + 0.1 * 1000.0 * (nowS - observation->timestampS);
            // The first command computed from this frame: capture to the command on its way.
            if (observation->timestampS > measured_.lastCommandedCaptureS) {
                measured_.lastCommandedCaptureS = observation->timestampS;
                measured_.captureToCommandMs.record(1000.0 *
                                                    (robot_.clock() - observation->timestampS));
            }
        }
    }
    ++measured_.controlTicks;

    // Loop figures on the wall clock.
    loopRate_.tick(wallS);

    // After the command: the snapshot for the GUI, at its rate.
    if (lastSnapshotS_ < 0.0 || nowS - lastSnapshotS_ >= 1.0 / settings_.snapshotRateHz)
        publishSnapshot(nowS, robot, observation);
}

void RealtimeRuntime::publishSnapshot(double nowS, const RobotState& robot,
                                      const std::shared_ptr<const TargetObservation>& observation) {
    lastSnapshotS_ = nowS;
    control_.refreshSnapshots(nowS);
    LoopStats stats;
    stats.cameraFps = cameraFps_;
    stats.perceptionMs = perceptionMs_;
    stats.controlRateHz = loopRate_.rateHz();
    stats.controlJitterMs = loopRate_.periodStdDevMs();
    stats.cameraToCommandLatencyMs = latencyMs_;
    auto snap = std::make_shared<SessionSnapshot>();
    snap->mode = control_.mode();
    snap->statusText = control_.statusText();
    snap->frame = frames_.latest();
    snap->intrinsics = intrinsics_;
    snap->observation = observation;
    snap->robot = robot;
    if (robot_.linkStatus) snap->link = robot_.linkStatus();
    snap->stats = stats;
    {
        std::lock_guard lock(contourMutex_);
        snap->contour = contourPoints_;
        if (snap->mode == OperatorMode::Idle && !trackerProblem_.empty())
            snap->statusText = trackerProblem_;
    }
    snap->stepRun = control_.stepRun();
    snap->autotuneRun = control_.autotuneRun();
    snap->clampedCommands = control_.clampedCommands() + robot.clampedCommands;
    snap->watchdogHolds = control_.watchdogHolds();
    snap->holds = control_.holds();
    snap->calibration = control_.calibrationMotion();
    snapshots_.publish(std::move(snap));
}

}  // namespace vgr
