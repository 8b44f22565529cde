#include "drivers/CameraMountedRobot.h"

#include <cstdio>

namespace vgr {

RobotState cameraStateFromFlange(const RobotState& flangeState, const Pose& cameraInFlange) {
    RobotState s = flangeState;
    s.toolInBase = flangeState.toolInBase * cameraInFlange;
    // A rigid body: the camera's centre moves with the flange plus the turn about its lever.
    const Eigen::Vector3d lever = flangeState.toolInBase.linear() * cameraInFlange.translation();
    const Eigen::Vector3d w = flangeState.toolVelocity.tail<3>();
    s.toolVelocity.head<3>() = flangeState.toolVelocity.head<3>() + w.cross(lever);
    return s;
}

RobotCommand flangeCommandFromCamera(const RobotCommand& cameraCommand,
                                     const Pose& cameraInFlange) {
    RobotCommand c = cameraCommand;
    c.targetToolInBase = cameraCommand.targetToolInBase * cameraInFlange.inverse();
    const Eigen::Vector3d lever = c.targetToolInBase.linear() * cameraInFlange.translation();
    const Eigen::Vector3d w = cameraCommand.velocityFeedForward.tail<3>();
    c.velocityFeedForward.head<3>() = cameraCommand.velocityFeedForward.head<3>() - w.cross(lever);
    return c;
}

CameraMountedRobot::CameraMountedRobot(std::shared_ptr<Robot> robot, const Pose& cameraInFlange)
    : robot_(std::move(robot)), cameraInFlange_(cameraInFlange) {}

Status CameraMountedRobot::send(const RobotCommand& command) {
    return robot_->send(flangeCommandFromCamera(command, cameraInFlange_));
}

RobotState CameraMountedRobot::state() const {
    return cameraStateFromFlange(robot_->state(), cameraInFlange_);
}

std::string CameraMountedRobot::describe() const {
    const Eigen::Vector3d t = cameraInFlange_.translation();
    char text[96];
    std::snprintf(text, sizeof text, " with its camera mounted at (%.1f, %.1f, %.1f) mm", t.x(),
                  t.y(), t.z());
    return robot_->describe() + text;
}

}  // namespace vgr
