#pragma once
// A robot seen through its camera mount: presents the camera (flange * mount) as the tool that
// the loops measure and command, and turns their commands back into flange poses for the robot
// it wraps. This is where a calibrated camera-to-flange mount enters the loops, whatever the
// robot driver: with it, tracking holds the camera where the loops want it even when the camera
// sits on a bracket far off the flange. Thread safety is that of the wrapped robot.

#include "core/geometry/Pose.h"
#include "drivers/Robot.h"

#include <memory>

namespace vgr {

// Pure conversions, for tests and for drivers that need them without the wrapper.
RobotState cameraStateFromFlange(const RobotState& flangeState, const Pose& cameraInFlange);
RobotCommand flangeCommandFromCamera(const RobotCommand& cameraCommand, const Pose& cameraInFlange);

class CameraMountedRobot final : public Robot {
  public:
    CameraMountedRobot(std::shared_ptr<Robot> robot, const Pose& cameraInFlange);

    Status connect() override { return robot_->connect(); }
    void disconnect() override { robot_->disconnect(); }
    Status setEnabled(bool enabled) override { return robot_->setEnabled(enabled); }
    Status send(const RobotCommand& command) override;
    void stopNow() override { robot_->stopNow(); }
    RobotState state() const override;
    std::string describe() const override;
    void setErrorHandler(std::function<void(const std::string&)> handler) override {
        robot_->setErrorHandler(std::move(handler));
    }

  private:
    std::shared_ptr<Robot> robot_;
    const Pose cameraInFlange_;
};

}  // namespace vgr
