#include "core/runtime/CellLoop.h"

#include <cmath>

namespace vgr {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

// Control places a tracked target where both cameras see it (ControlSettings::camera).
RuntimeSettings withCamera(RuntimeSettings settings, const Intrinsics& intrinsics) {
    settings.control.camera = intrinsics;
    return settings;
}

}  // namespace

CellLoop::CellLoop(Mailbox<Frame>& frames, Intrinsics intrinsics, RobotPort robot,
                   RuntimeSettings settings)
    : frames_(frames),
      intrinsics_(intrinsics),
      robot_(std::move(robot)),
      settings_(withCamera(std::move(settings), intrinsics)),
      tracking_(settings_.perception, cameraPoses_),
      control_(settings_.gains, settings_.limits, settings_.control, cameraPoses_),
      gainsCopy_(settings_.gains),
      startOnSelect_(settings_.startTrackingOnSelect),
      loopRate_(1.0, static_cast<std::size_t>(4.0 * settings_.control.rateHz) + 16),
      wallEpoch_(std::chrono::steady_clock::now()) {
    actions_.reserve(16);
    pending_.reserve(16);
    tracking_.setIntrinsics(intrinsics_);
    tracking_.setContourPreview(settings_.control.contourSpeedMmS * settings_.contourPreviewS);
    snapshots_.publish(std::make_shared<const SessionSnapshot>());
}

std::shared_ptr<const SessionSnapshot> CellLoop::snapshot() const { return snapshots_.latest(); }

void CellLoop::post(Action action) {
    std::lock_guard lock(actionMutex_);
    actions_.push_back(std::move(action));
}

void CellLoop::selectTarget(cv::Point2i pixel) {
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
void CellLoop::startTracking() { pendingStartOnLock_ = true; }

void CellLoop::setContourPoints(const ContourPoints& points) {
    {
        std::lock_guard lock(contourMutex_);
        contourPoints_ = points;
        contourPath_.reset();
        trackerProblem_.clear();
    }
    pendingStartOnContour_ = false;  // a Start before a re-pick was for the old path
    if (points.hasEnd) tracking_.requestContour(points);
}

// The tracker measures the picked points on its next frame: a Start pressed in between waits
// for that measurement (the contour starts as soon as the path has depth) instead of refusing
// the operator; a pick that cannot be measured says why.
void CellLoop::startContour() {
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

void CellLoop::startStepTest(Axis axis, double amplitude, double durationS) {
    post(StepRequest{axis, amplitude, durationS});
}

void CellLoop::startAutotune(Axis axis) { post(AutotuneRequest{axis}); }

void CellLoop::startCalibrationMoves(std::shared_ptr<const calib::HandEyePosePlan> plan) {
    pendingStartOnLock_ = false;
    pendingStartOnContour_ = false;
    if (plan) post(CalibrationMovesRequest{std::move(plan)});
}

void CellLoop::calibrationSampleTaken() { post(CalibrationSampleTaken{}); }

void CellLoop::stop() {
    // Straight to the robot from the caller's thread, and the controller stops on its next tick.
    stopRobotNow();
    stopRequested_ = true;
    pendingStartOnLock_ = false;
    pendingStartOnContour_ = false;
}

GainProfile CellLoop::gains() const {
    std::lock_guard lock(gainsMutex_);
    return gainsCopy_;
}

void CellLoop::setGains(const GainProfile& profile) {
    {
        std::lock_guard lock(gainsMutex_);
        gainsCopy_ = profile;
    }
    post(GainsRequest{profile});
}

TrackingResult CellLoop::processFrame(const Frame& frame) {
    TrackingResult result = tracking_.process(frame);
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
    return result;
}

RobotSample CellLoop::sampleRobot() {
    RobotSample sample;
    sample.state = robot_.state();
    sample.nowS = robot_.clock();
    cameraPoses_.push(sample.state.timestampS, sample.state.toolInBase);
    return sample;
}

void CellLoop::apply(const Action& action, const RobotState& robot, double nowS) {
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

ControlOutput CellLoop::controlTick(const RobotSample& sample, TickKind kind) {
    const double nowS = sample.nowS;
    const RobotState& robot = sample.state;
    if (stopRequested_.exchange(false)) control_.operatorStop();
    {
        std::lock_guard lock(actionMutex_);
        pending_.swap(actions_);
    }
    for (const Action& a : pending_) apply(a, robot, nowS);
    pending_.clear();

    const auto observation = observations_.latest();
    const ControlOutput out = control_.tick(nowS, robot, observation);
    if (out.stopRobot) robot_.stopNow();
    if (out.command) {
        robot_.send(*out.command);
        if (observation)
            latencyMs_ = 0.9 * latencyMs_ + 0.1 * 1000.0 * (nowS - observation->timestampS);
    }
    if (kind == TickKind::Scheduled)
        loopRate_.tick(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wallEpoch_).count());

    // After the command: the snapshot for the GUI, at its rate.
    // (A microsecond early counts: at the control rate a snapshot is due every tick.)
    if (lastSnapshotS_ < 0.0 || nowS - lastSnapshotS_ >= 1.0 / settings_.snapshotRateHz - 1e-6) {
        lastSnapshotS_ = nowS;
        publishSnapshot(nowS, robot, observation);
    }
    return out;
}

void CellLoop::publishSnapshot(double nowS, const RobotState& robot,
                               const std::shared_ptr<const TargetObservation>& observation) {
    control_.refreshSnapshots(nowS);
    auto snap = std::make_shared<SessionSnapshot>();
    snap->mode = control_.mode();
    snap->statusText = control_.statusText();
    snap->frame = frames_.latest();
    snap->intrinsics = intrinsics_;
    {
        const Vector6d held = control_.defaultSetpoints();
        snap->heldAtMm = held.head<3>();
        if (held[2] > 0.0)
            snap->holdPointPx = cv::Point2d(intrinsics_.cx + intrinsics_.fx * held[0] / held[2],
                                            intrinsics_.cy + intrinsics_.fy * held[1] / held[2]);
    }
    snap->observation = observation;
    snap->robot = robot;
    if (robot_.linkStatus) snap->link = robot_.linkStatus();
    snap->stats.cameraFps = cameraFps_;
    snap->stats.perceptionMs = perceptionMs_;
    snap->stats.controlRateHz = loopRate_.rateHz();
    snap->stats.controlJitterMs = loopRate_.periodStdDevMs();
    snap->stats.cameraToCommandLatencyMs = latencyMs_;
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
