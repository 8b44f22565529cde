#include "LockstepSimSession.h"

namespace vgr::test {

namespace {
constexpr double kPeriodS = 0.01;
}

LockstepSimSession::LockstepSimSession(const sim::Scene& scene, std::uint64_t seed)
    : cell_(std::make_unique<sim::SimCell>(scene, seed)),
      robot_(cell_->robot()),
      camera_(cell_->camera()),
      control_(GainProfile{}, limits_, ControlSettings{}, poses_) {
    (void)robot_->connect();
    (void)robot_->setEnabled(true);
    cell_->advanceTo(0.0);
    publish();
}

LockstepSimSession::~LockstepSimSession() { camera_->stop(); }

void LockstepSimSession::renderFrames(bool on) {
    if (on == rendering_) return;
    rendering_ = on;
    if (on)
        (void)camera_->start();
    else
        camera_->stop();
}

std::size_t LockstepSimSession::advance(double seconds) {
    std::size_t delivered = 0;
    const double end = now_ + seconds - 1e-9;
    while (now_ < end) {
        now_ += kPeriodS;
        const auto frames = cell_->advanceTo(now_);
        delivered += frames.size();
        if (!frames.empty()) newestFrame_ = frames.back();
        const RobotState state = robot_->state();
        poses_.push(state.timestampS, state.toolInBase);
        const ControlOutput out = control_.tick(now_, state, nullptr);
        if (out.stopRobot) robot_->stopNow();
        if (out.command) (void)robot_->send(*out.command);
        publish();
    }
    return delivered;
}

void LockstepSimSession::publish() {
    auto s = std::make_shared<SessionSnapshot>();
    s->mode = control_.mode();
    s->statusText = control_.statusText();
    s->frame = newestFrame_;
    s->intrinsics = camera_->intrinsics();
    s->robot = robot_->state();
    s->calibration = control_.calibrationMotion();
    snapshot_ = std::move(s);
}

void LockstepSimSession::startCalibrationMoves(std::shared_ptr<const calib::HandEyePosePlan> plan) {
    control_.startCalibrationMoves(std::move(plan), robot_->state(), now_);
    publish();
}

void LockstepSimSession::calibrationSampleTaken() {
    control_.calibrationSampleTaken(now_);
    publish();
}

void LockstepSimSession::stop() {
    ++stopCalls;
    robot_->stopNow();
    control_.operatorStop();
    publish();
}

}  // namespace vgr::test
