#pragma once
// The robot as the controller sees it: state in, absolute pose commands out (EGM style).

#include "core/geometry/Pose.h"

#include <cstdint>
#include <optional>
#include <string>

namespace vgr {

enum class RobotMode { Disconnected, Idle, Moving, Fault };

const char* toString(RobotMode mode);

struct RobotState;
// The tool pose of `state` carried to `timeS` by its velocity, for at most `maxAheadS` (and
// never backwards): where a camera riding on the tool is between two robot states.
Pose extrapolatedToolPose(const RobotState& state, double timeS, double maxAheadS);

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

// What a driver's link to its controller looks like, for the operator: the GUI shows these as
// they are, so it needs no concrete driver. Figures a driver does not measure stay empty.
struct RobotLinkStatus {
    std::string protocol;  // "EGM", ...; empty: the driver reports no link
    std::string peer;      // the controller's address, e.g. "192.168.125.1:6510"
    std::string motors;    // as the controller reports them: "on", "off", "undefined"
    std::string motion;    // the external-guidance state: "running", "stopped", ...
    std::string program;   // the robot program: "running", "stopped", "undefined"
    std::string motionName = "guidance";  // what the controller calls them ("EGM", "RAPID")
    std::string programName = "program";
    std::optional<double> messageRateHz;       // controller messages per second, last second
    std::optional<double> intervalJitterMs;    // standard deviation of their interval
    std::optional<double> sinceLastMessageMs;  // age of the newest message
    std::optional<double> replyP50Ms;          // message received -> answer sent
    std::optional<double> replyP99Ms;
    std::uint64_t rejectedDatagrams = 0;  // malformed, or from another address
};

}  // namespace vgr
