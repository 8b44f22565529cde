#include "drivers/sim/SimFacades.h"

#include "drivers/sim/SimCellCore.h"

#include <cmath>

namespace vgr::sim {

SimCamera::SimCamera(std::shared_ptr<SimCellCore> core) : core_(std::move(core)) {}

Status SimCamera::start() {
    core_->setPublishing(true);
    return Status::success();
}

void SimCamera::stop() { core_->setPublishing(false); }
bool SimCamera::running() const { return core_->publishing(); }
Intrinsics SimCamera::intrinsics() const { return core_->intrinsics(); }
FrameMailbox& SimCamera::frames() { return core_->frames(); }

std::string SimCamera::describe() const {
    const CameraModel& c = core_->scene().camera;
    return "simulated stereo camera (scene '" + core_->scene().name + "', " +
           std::to_string(c.width) + "x" + std::to_string(c.height) + " at " +
           std::to_string(static_cast<int>(std::lround(c.fps))) + " fps, baseline " +
           std::to_string(static_cast<int>(std::lround(c.baselineMm))) + " mm)";
}

void SimCamera::setErrorHandler(ErrorHandler handler) {
    core_->setCameraErrorHandler(std::move(handler));
}

StereoMatching* SimCamera::stereoMatching() { return core_->matcherControls() ? this : nullptr; }

void SimCamera::setStereoFocus(std::optional<stereo::StereoFocus> focus) {
    core_->setStereoFocus(focus);
}

Status SimCamera::setMatcherSettings(const stereo::StereoMatcherSettings& settings) {
    if (!core_->matcherControls())
        return Status::failure("this simulated camera ray-casts its depth: it has no matcher");
    return core_->matcherControls()->requestSettings(settings);
}

stereo::StereoMatcherSettings SimCamera::matcherSettings() const {
    const auto* controls = core_->matcherControls();
    return controls ? controls->settings() : core_->scene().camera.matcher;
}

std::shared_ptr<const stereo::StereoView> SimCamera::newestStereoView() const {
    const auto* controls = core_->matcherControls();
    return controls ? controls->newestView() : nullptr;
}

double SimCamera::frameIntervalS() const { return 1.0 / core_->scene().camera.fps; }

SimRobot::SimRobot(std::shared_ptr<SimCellCore> core) : core_(std::move(core)) {}

Status SimRobot::connect() { return core_->robotConnect(); }
void SimRobot::disconnect() { core_->robotDisconnect(); }
Status SimRobot::setEnabled(bool enabled) { return core_->robotSetEnabled(enabled); }
Status SimRobot::send(const RobotCommand& command) { return core_->robotSend(command); }
void SimRobot::stopNow() { core_->robotStopNow(); }
RobotState SimRobot::state() const { return core_->robotState(); }

std::optional<RobotCapabilities> SimRobot::capabilities() const {
    const RobotModel& r = core_->scene().robot;
    RobotCapabilities c;
    c.workspaceMinMm = r.workspaceMinMm;
    c.workspaceMaxMm = r.workspaceMaxMm;
    c.maxLinearSpeedMmS = r.maxLinearSpeedMmS;
    c.maxLinearAccelMmS2 = r.maxLinearAccelMmS2;
    c.maxAngularSpeedRadS = r.maxAngularSpeedRadS;
    c.maxAngularAccelRadS2 = r.maxAngularAccelRadS2;
    c.latencyS = r.latencyS;
    return c;
}

std::string SimRobot::describe() const {
    return "simulated robot (scene '" + core_->scene().name + "', latency " +
           std::to_string(static_cast<int>(std::lround(core_->scene().robot.latencyS * 1000.0))) +
           " ms)";
}

void SimRobot::setErrorHandler(std::function<void(const std::string&)> handler) {
    core_->setRobotErrorHandler(std::move(handler));
}

}  // namespace vgr::sim
