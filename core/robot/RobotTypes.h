#pragma once
// The robot as the controller sees it: state in, absolute pose commands out (EGM style).

#include "core/geometry/Pose.h"

#include <cstdint>

namespace vgr {

enum class RobotMode { Disconnected, Idle, Moving, Fault };

const char* toString(RobotMode mode);

struct RobotState {
    double timestampS = 0.0;
    Pose toolInBase = Pose::Identity();        // tool = left camera optical centre
    Vector6d toolVelocity = Vector6d::Zero();  // mm/s and rad/s, base frame
    RobotMode mode = RobotMode::Disconnected;
    bool enabled = false;
    bool linkHealthy = false;
    std::uint64_t clampedCommands = 0;  // commands the robot side had to limit
};

struct RobotCommand {
    double timestampS = 0.0;  // when the controller issued it
    Pose targetToolInBase = Pose::Identity();
    // Optional feed-forward velocity of the target pose (mm/s, rad/s, base frame).
    Vector6d velocityFeedForward = Vector6d::Zero();
};

}  // namespace vgr
