#include "core/runtime/RealtimeRuntime.h"

#include "core/runtime/RunStatistics.h"

#include <chrono>
#include <cmath>

namespace vgr {

namespace {

constexpr auto kWakeUp = std::chrono::milliseconds(50);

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
      startOnSelect_(settings_.startTrackingOnSelect) {
    actions_.reserve(16);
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
    double lastFrameS = -1.0;
    while (!quit_) {
        auto [frame, version] = frames_.waitNewer(seen, kWakeUp);
        if (quit_) break;
        if (!frame || version == seen) continue;
        seen = version;
        TrackingResult result = tracking_.process(*frame);
        observations_.publish(result.observation);
        // Smoothed figures for the status bar.
        if (lastFrameS >= 0.0 && frame->timestampS > lastFrameS) {
            const double fps = 1.0 / (frame->timestampS - lastFrameS);
            cameraFps_ = 0.9 * cameraFps_.load() + 0.1 * fps;
        }
        lastFrameS = frame->timestampS;
        if (result.perceptionMs)
            perceptionMs_ = 0.9 * perceptionMs_.load() + 0.1 * *result.perceptionMs;
        if (result.contourPath || !result.problem.empty()) {
            std::lock_guard lock(contourMutex_);
            // A contour result for points the operator has since re-picked (the frame was in
            // work when the new click came) is neither the path nor its problem: the next frame
            // measures the new points.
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
    std::vector<Action> pending;
    pending.reserve(16);
    // Ticks per second over the last second: deadline pacing runs a few ticks back to back
    // after a stall, whose inverted periods would read as thousands of hertz.
    LoopRateMeter loopRate(1.0, static_cast<std::size_t>(4.0 * settings_.control.rateHz) + 16);
    double lastSnapshotS = -1.0;
    double latencyMs = 0.0;
    const auto wallEpoch = Clock::now();

    while (!quit_) {
        const RobotState robot = robot_.state();
        const double nowS = robot_.clock();  // after the state, so its stamp is not in the future
        cameraPoses_.push(robot.timestampS, robot.toolInBase);

        if (stopRequested_.exchange(false)) control_.operatorStop();
        {
            std::lock_guard lock(actionMutex_);
            pending.swap(actions_);
        }
        for (const Action& a : pending) apply(a, robot, nowS);
        pending.clear();

        const auto observation = observations_.latest();
        const ControlOutput out = control_.tick(nowS, robot, observation);
        if (out.stopRobot) robot_.stopNow();
        if (out.command) {
            robot_.send(*out.command);
            if (observation)
                latencyMs = 0.9 * latencyMs + 0.1 * 1000.0 * (nowS - observation->timestampS);
        }

        // Loop figures on the wall clock.
        const double wall = std::chrono::duration<double>(Clock::now() - wallEpoch).count();
        loopRate.tick(wall);

        // After the command: the snapshot for the GUI, at its rate.
        if (lastSnapshotS < 0.0 || nowS - lastSnapshotS >= 1.0 / settings_.snapshotRateHz) {
            lastSnapshotS = nowS;
            control_.refreshSnapshots(nowS);
            LoopStats stats;
            stats.cameraFps = cameraFps_;
            stats.perceptionMs = perceptionMs_;
            stats.controlRateHz = loopRate.rateHz();
            stats.controlJitterMs = loopRate.periodStdDevMs();
            stats.cameraToCommandLatencyMs = latencyMs;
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

        next += period;
        const auto nowWall = Clock::now();
        if (next < nowWall - 5 * period) next = nowWall;  // fell far behind: do not burst
        std::this_thread::sleep_until(next);
    }
}

}  // namespace vgr
