#include "drivers/sim/SimCellCore.h"

#include "core/common/RealtimePriority.h"

#include <algorithm>
#include <cmath>

namespace vgr::sim {

namespace {

constexpr double kPoseHistoryS = 2.0;
constexpr std::size_t kFrameTruthsKept = 300;
constexpr std::uint64_t kMaxCatchUpSteps = 5000;
constexpr auto kRobotThreadPeriod = std::chrono::milliseconds(4);  // 250 Hz, 1 ms substeps
constexpr auto kStopTimeout = std::chrono::seconds(2);

// SplitMix64: decorrelates (seed, frame index) into a per-frame RNG state.
std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

std::int64_t steadyNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

}  // namespace

SimCellCore::SimCellCore(Scene scene, std::uint64_t seed)
    : scene_(std::move(scene)),
      seed_(seed),
      intrinsics_(intrinsicsOf(scene_.camera)),
      renderer_(scene_),
      dynamics_(scene_.robot) {
    for (const auto& o : scene_.objects) motions_.emplace_back(o);
    if (scene_.camera.matchedDepth) {
        // The scene's pair is rendered rectified (the parser refuses distortion and a right
        // camera off its place with matched depth), with the renderer's pinhole.
        auto pipeline = stereo::StereoPipeline::create(
            stereo::StereoRectification::alreadyRectified(intrinsics_), scene_.camera.matcher);
        // The parser checked the settings; a failure here is a programming error.
        if (pipeline) {
            matcher_ = std::move(pipeline).value();
            matcherControls_ =
                std::make_unique<stereo::StereoMatcherControls>(matcher_->settings());
        }
    }
}

void SimCellCore::setStereoFocus(std::optional<stereo::StereoFocus> focus) {
    if (matcherControls_) matcherControls_->setFocus(focus);
}

// ---- clock ----------------------------------------------------------------------------------

double SimCellCore::now() const {
    if (realtime_.load()) {
        return realtimeBaseS_.load() +
               1e-9 * static_cast<double>(steadyNs() - realtimeStartNs_.load());
    }
    return lockstepClockS_.load();
}

void SimCellCore::stepRobotLocked(double timeS) {
    const double ticks = std::floor(timeS / kRobotStepS + 1e-9);
    if (!(ticks >= 0.0)) return;
    const auto target = static_cast<std::uint64_t>(ticks);
    if (target > robotSteps_ + kMaxCatchUpSteps) robotSteps_ = target - kMaxCatchUpSteps;
    while (robotSteps_ < target) {
        dynamics_.step(static_cast<double>(robotSteps_) * kRobotStepS, kRobotStepS);
        ++robotSteps_;
        const double t = static_cast<double>(robotSteps_) * kRobotStepS;
        if (!externalTool_) poseHistory_.emplace_back(t, dynamics_.pose());
        while (!poseHistory_.empty() && poseHistory_.front().first < t - kPoseHistoryS) {
            poseHistory_.pop_front();
        }
    }
}

Pose SimCellCore::cameraPoseAtLocked(double timeS) const {
    if (externalTool_) return externalTool_(timeS) * scene_.camera.mount;
    const double dt = timeS - static_cast<double>(robotSteps_) * kRobotStepS;
    Pose p = dynamics_.pose();
    const Vector6d v = dynamics_.velocity();
    p.translation() += v.head<3>() * dt;
    const Eigen::Vector3d w = v.tail<3>();
    if (w.norm() * std::abs(dt) > 0.0) {
        p.linear() =
            Eigen::AngleAxisd(w.norm() * dt, w.normalized()).toRotationMatrix() * p.linear();
    }
    return p * scene_.camera.mount;  // the robot moves the flange; the camera sits on it
}

std::shared_ptr<const Frame> SimCellCore::captureFrame(std::uint64_t index,
                                                       const Pose& cameraInBase) {
    const double t = frameTime(index);
    const std::vector<ObjectState> states = objectStatesAt(t);
    std::vector<Pose> poses;
    poses.reserve(states.size());
    for (const auto& s : states) poses.push_back(s.pose);

    auto frame = std::make_shared<Frame>();
    frame->sequence = index + 1;
    frame->timestampS = t;
    renderer_.render(cameraInBase, poses, mix(seed_ ^ mix(index)), scene_.camera.renderRight,
                     *frame);
    if (matcher_) {
        // The cloud a real stereo camera would give: matched on the rendered pair (checked
        // to be the pipeline's size when the scene was read).
        (void)matcherControls_->runStereoStep(*matcher_, frame->left, frame->right, matched_,
                                              *frame);
    }

    CellTruth truth;
    truth.timeS = t;
    truth.frameSequence = frame->sequence;
    truth.cameraInBase = cameraInBase;
    // The true surface on the optical axis, cast exactly rather than read from a pixel (the
    // axis passes between the four centre pixels).
    if (const auto hit = renderer_.castRay(cameraInBase, poses, Eigen::Vector3d::UnitZ())) {
        truth.centreDepthMm = hit->depthMm;
        truth.centreNormalInCamera = hit->normalInCamera;
    }
    for (std::size_t i = 0; i < states.size(); ++i) {
        truth.objects.push_back({scene_.objects[i].name, states[i].pose, scene_.objects[i].sizeMm,
                                 states[i].velocityMmS, scene_.objects[i].shape});
    }
    {
        std::lock_guard lock(framesMutex_);
        frameTruths_.push_back(std::move(truth));
        while (frameTruths_.size() > kFrameTruthsKept) frameTruths_.pop_front();
    }
    return frame;
}

void SimCellCore::deliver(const std::shared_ptr<const Frame>& frame) { mailbox_.publish(frame); }

std::vector<std::shared_ptr<const Frame>> SimCellCore::advanceTo(double timeS) {
    std::vector<std::shared_ptr<const Frame>> delivered;
    std::lock_guard lockstep(lockstepMutex_);
    if (realtime_.load()) {
        reportCamera("simulated cell: advanceTo() ignored while real time runs");
        return delivered;
    }
    if (!(timeS >= lockstepClockS_.load())) return delivered;  // never backwards; NaN too

    for (;;) {
        std::uint64_t index;
        {
            std::lock_guard lock(framesMutex_);
            index = nextFrameIndex_;
        }
        const double capture = frameTime(index);
        if (capture > timeS) break;
        Pose camera;
        {
            std::lock_guard lock(robotMutex_);
            stepRobotLocked(capture);
            lockstepClockS_.store(std::max(lockstepClockS_.load(), capture));
            camera = cameraPoseAtLocked(capture);
        }
        std::shared_ptr<const Frame> frame;
        if (publishing_.load()) frame = captureFrame(index, camera);
        std::lock_guard lock(framesMutex_);
        if (frame) pendingFrames_.push_back({capture + scene_.camera.deliveryLatencyS, frame});
        nextFrameIndex_ = index + 1;
    }
    {
        std::lock_guard lock(robotMutex_);
        stepRobotLocked(timeS);
        lockstepClockS_.store(timeS);
    }
    std::vector<std::shared_ptr<const Frame>> due;
    {
        std::lock_guard lock(framesMutex_);
        while (!pendingFrames_.empty() && pendingFrames_.front().deliveryS <= timeS + 1e-12) {
            due.push_back(pendingFrames_.front().frame);
            pendingFrames_.pop_front();
        }
    }
    for (const auto& f : due) deliver(f);
    return due;
}

// ---- real time ------------------------------------------------------------------------------

Status SimCellCore::startRealtime(const std::shared_ptr<SimCellCore>& self, int threadPriority) {
    std::lock_guard lockstep(lockstepMutex_);
    if (realtime_.load()) return Status::failure("simulated cell: real time is already running");
    if (threadsRunning_.load() != 0) {
        return Status::failure("simulated cell: the previous real-time threads have not ended");
    }
    realtimeBaseS_.store(lockstepClockS_.load());
    realtimeStartNs_.store(steadyNs());
    stopRequested_.store(false);
    threadsRunning_.store(2);
    realtime_.store(true);
    robotThread_ = std::thread([self] { self->robotLoop(); });
    cameraThread_ = std::thread([self] { self->cameraLoop(); });
    const std::string camera = raiseToRealtimePriority(cameraThread_, threadPriority);
    const std::string robot = raiseToRealtimePriority(robotThread_, threadPriority);
    schedulingNote_ = camera == robot ? camera : "camera at " + camera + ", robot at " + robot;
    return Status::success();
}

void SimCellCore::stopRealtime() {
    std::lock_guard lockstep(lockstepMutex_);
    if (!realtime_.load()) return;
    {
        std::lock_guard lock(wakeMutex_);
        stopRequested_.store(true);
    }
    wake_.notify_all();
    bool ended;
    {
        std::unique_lock lock(wakeMutex_);
        ended = wake_.wait_for(lock, kStopTimeout, [&] { return threadsRunning_.load() == 0; });
    }
    for (std::thread* t : {&robotThread_, &cameraThread_}) {
        if (!t->joinable()) continue;
        if (ended)
            t->join();
        else
            t->detach();  // it holds the core by shared_ptr, so nothing dangles
    }
    const double end = now();
    {
        std::lock_guard lock(robotMutex_);
        stepRobotLocked(end);
        lockstepClockS_.store(end);
        realtime_.store(false);
    }
    if (!ended) reportCamera("simulated cell: real-time threads did not stop within 2 s");
}

void SimCellCore::robotLoop() {
    while (!stopRequested_.load()) {
        const double t = now();
        {
            std::lock_guard lock(robotMutex_);
            stepRobotLocked(t);
        }
        std::unique_lock lock(wakeMutex_);
        wake_.wait_for(lock, kRobotThreadPeriod, [&] { return stopRequested_.load(); });
    }
    {
        std::lock_guard lock(wakeMutex_);
        --threadsRunning_;
    }
    wake_.notify_all();
}

void SimCellCore::cameraLoop() {
    const double fps = scene_.camera.fps;
    auto steadyAt = [&](double simS) {
        const auto ns = realtimeStartNs_.load() +
                        static_cast<std::int64_t>((simS - realtimeBaseS_.load()) * 1e9);
        return std::chrono::steady_clock::time_point(std::chrono::nanoseconds(ns));
    };
    // Sleeps until simulated time `simS`; false when asked to stop.
    auto sleepUntil = [&](double simS) {
        std::unique_lock lock(wakeMutex_);
        return !wake_.wait_until(lock, steadyAt(simS), [&] { return stopRequested_.load(); });
    };
    std::uint64_t index;
    {
        std::lock_guard lock(framesMutex_);
        index = std::max(nextFrameIndex_, static_cast<std::uint64_t>(std::ceil(now() * fps)));
    }
    while (!stopRequested_.load()) {
        const double capture = frameTime(index);
        if (!sleepUntil(capture)) break;
        if (publishing_.load()) {
            Pose camera;
            {
                std::lock_guard lock(robotMutex_);
                stepRobotLocked(capture);
                camera = cameraPoseAtLocked(capture);
            }
            const auto frame = captureFrame(index, camera);
            if (!sleepUntil(capture + scene_.camera.deliveryLatencyS)) break;
            deliver(frame);
        }
        std::uint64_t next = index + 1;
        const double t = now();
        if (t > frameTime(next) + 0.5 / fps) {
            next = static_cast<std::uint64_t>(std::ceil(t * fps));
            if (!overrunReported_) {
                overrunReported_ = true;
                reportCamera("simulated camera: rendering is slower than " +
                             std::to_string(static_cast<int>(fps)) + " fps; frames are dropped");
            }
        }
        {
            std::lock_guard lock(framesMutex_);
            nextFrameIndex_ = next;
        }
        index = next;
    }
    {
        std::lock_guard lock(wakeMutex_);
        --threadsRunning_;
    }
    wake_.notify_all();
}

// ---- truth ----------------------------------------------------------------------------------

std::vector<ObjectState> SimCellCore::objectStatesAt(double timeS) const {
    std::vector<ObjectState> states;
    states.reserve(motions_.size());
    std::lock_guard lock(overrideMutex_);
    for (std::size_t i = 0; i < motions_.size(); ++i) {
        const auto it = overrides_.find(scene_.objects[i].name);
        if (it != overrides_.end()) {
            states.push_back({it->second, Eigen::Vector3d::Zero()});
        } else {
            states.push_back(motions_[i].at(timeS));
        }
    }
    return states;
}

CellTruth SimCellCore::truthAt(double timeS) const {
    CellTruth truth;
    truth.timeS = timeS;
    const std::vector<ObjectState> states = objectStatesAt(timeS);
    for (std::size_t i = 0; i < states.size(); ++i) {
        truth.objects.push_back({scene_.objects[i].name, states[i].pose, scene_.objects[i].sizeMm,
                                 states[i].velocityMmS, scene_.objects[i].shape});
    }
    std::lock_guard lock(robotMutex_);
    const double stepTime = static_cast<double>(robotSteps_) * kRobotStepS;
    if (externalTool_ || timeS >= stepTime - kRobotStepS || poseHistory_.empty()) {
        truth.cameraInBase = externalTool_
                                 ? externalTool_(timeS) * scene_.camera.mount
                                 : cameraPoseAtLocked(std::min(timeS, stepTime + kRobotStepS));
    } else {
        // The newest recorded pose at or before timeS (the oldest one if timeS is older).
        const auto it = std::upper_bound(poseHistory_.begin(), poseHistory_.end(), timeS,
                                         [](double t, const auto& e) { return t < e.first; });
        truth.cameraInBase =
            (it == poseHistory_.begin() ? it->second : std::prev(it)->second) * scene_.camera.mount;
    }
    return truth;
}

std::optional<CellTruth> SimCellCore::truthOfFrame(std::uint64_t sequence) const {
    std::lock_guard lock(framesMutex_);
    for (auto it = frameTruths_.rbegin(); it != frameTruths_.rend(); ++it) {
        if (it->frameSequence == sequence) return *it;
    }
    return std::nullopt;
}

void SimCellCore::setObjectOverride(const std::string& name, std::optional<Pose> poseInBase) {
    std::lock_guard lock(overrideMutex_);
    if (poseInBase && isFinite(*poseInBase)) {
        overrides_[name] = *poseInBase;
    } else {
        overrides_.erase(name);
    }
}

std::optional<Eigen::Vector2d> SimCellCore::project(const Eigen::Vector3d& pointInBase) const {
    Pose camera;
    {
        std::lock_guard lock(robotMutex_);
        camera = (externalTool_ ? externalTool_(now()) : dynamics_.pose()) * scene_.camera.mount;
    }
    const Eigen::Vector3d p = camera.inverse() * pointInBase;
    if (p.z() <= 1e-6) return std::nullopt;
    const Eigen::Vector2d uv(intrinsics_.fx * p.x() / p.z() + intrinsics_.cx,
                             intrinsics_.fy * p.y() / p.z() + intrinsics_.cy);
    if (uv.x() < -0.5 || uv.y() < -0.5 || uv.x() > intrinsics_.width - 0.5 ||
        uv.y() > intrinsics_.height - 0.5) {
        return std::nullopt;
    }
    return uv;
}

std::optional<Eigen::Vector3d> SimCellCore::surfacePointAtPixel(
    const CellTruth& truth, const Eigen::Vector2d& pixel) const {
    std::vector<Pose> poses;
    for (const auto& o : truth.objects) poses.push_back(o.poseInBase);
    // castRay reads only what the scene fixed at construction: safe beside a rendering thread.
    const Eigen::Vector3d ray((pixel.x() - intrinsics_.cx) / intrinsics_.fx,
                              (pixel.y() - intrinsics_.cy) / intrinsics_.fy, 1.0);
    const auto hit = renderer_.castRay(truth.cameraInBase, poses, ray);
    if (!hit) return std::nullopt;
    return truth.cameraInBase * (ray * hit->depthMm);
}

void SimCellCore::followExternalTool(std::function<Pose(double)> source) {
    std::lock_guard lock(robotMutex_);
    externalTool_ = std::move(source);
    poseHistory_.clear();
}

// ---- robot ----------------------------------------------------------------------------------

Status SimCellCore::robotConnect() {
    std::lock_guard lock(robotMutex_);
    connected_ = true;
    return Status::success();
}

void SimCellCore::robotDisconnect() {
    std::lock_guard lock(robotMutex_);
    connected_ = false;
    enabled_ = false;
    dynamics_.brake();
}

Status SimCellCore::robotSetEnabled(bool enabled) {
    std::lock_guard lock(robotMutex_);
    if (!connected_) return Status::failure("simulated robot: not connected; call connect() first");
    enabled_ = enabled;
    if (!enabled) dynamics_.brake();
    return Status::success();
}

Status SimCellCore::robotSend(const RobotCommand& command) {
    const double received = now();
    RobotDynamics::Admission admission;
    bool newIncident = false;
    {
        std::lock_guard lock(robotMutex_);
        if (!connected_) return Status::failure("simulated robot: command rejected: not connected");
        if (!enabled_)
            return Status::failure("simulated robot: command rejected: motion is disabled");
        admission = dynamics_.submit(command, received);
        if (!admission.status.ok()) return admission.status;
        if (admission.clamped) {
            ++clampedCommands_;
            newIncident = !clampIncidentOpen_;
            clampIncidentOpen_ = true;
        } else {
            clampIncidentOpen_ = false;
        }
    }
    if (newIncident) reportRobot("simulated robot: command clamped: " + admission.clampReason);
    return Status::success();
}

void SimCellCore::robotStopNow() {
    std::lock_guard lock(robotMutex_);
    dynamics_.brake();
    enabled_ = false;
}

RobotState SimCellCore::robotState() const {
    std::lock_guard lock(robotMutex_);
    RobotState s;
    s.timestampS = static_cast<double>(robotSteps_) * kRobotStepS;
    s.toolInBase = dynamics_.pose();
    s.toolVelocity = dynamics_.velocity();
    s.mode = !connected_ ? RobotMode::Disconnected
                         : (dynamics_.atRest() ? RobotMode::Idle : RobotMode::Moving);
    s.enabled = enabled_;
    s.linkHealthy = connected_;
    s.clampedCommands = clampedCommands_;
    return s;
}

// ---- error handlers ---------------------------------------------------------------------------

void SimCellCore::setRobotErrorHandler(std::function<void(const std::string&)> handler) {
    std::lock_guard lock(handlerMutex_);
    robotErrorHandler_ = std::move(handler);
}

void SimCellCore::setCameraErrorHandler(ErrorHandler handler) {
    std::lock_guard lock(handlerMutex_);
    cameraErrorHandler_ = std::move(handler);
}

void SimCellCore::reportRobot(const std::string& message) {
    std::function<void(const std::string&)> handler;
    {
        std::lock_guard lock(handlerMutex_);
        handler = robotErrorHandler_;
    }
    if (handler) handler(message);
}

void SimCellCore::reportCamera(const std::string& message) {
    ErrorHandler handler;
    {
        std::lock_guard lock(handlerMutex_);
        handler = cameraErrorHandler_;
    }
    if (handler) handler(message);
}

}  // namespace vgr::sim
