#pragma once
// A robot driver: reports its state and takes absolute tool-pose targets (EGM style).
// Implementations never throw across this interface.

#include "core/common/Status.h"
#include "core/robot/RobotTypes.h"

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <string>

namespace vgr {

// What the arm itself can do, as its driver knows it (a simulated arm does; a controller over
// EGM does not say). A cell file that gives no limits takes them from here.
struct RobotCapabilities {
    Eigen::Vector3d workspaceMinMm = Eigen::Vector3d::Zero();  // tool position, base frame
    Eigen::Vector3d workspaceMaxMm = Eigen::Vector3d::Zero();
    double maxLinearSpeedMmS = 0.0;
    double maxLinearAccelMmS2 = 0.0;
    double maxAngularSpeedRadS = 0.0;
    double maxAngularAccelRadS2 = 0.0;
    double latencyS = 0.0;  // command to start of motion
};

class Robot {
  public:
    virtual ~Robot() = default;

    virtual Status connect() = 0;
    virtual void disconnect() = 0;  // bounded stop-and-wait of the driver's I/O
    // Motion is accepted only while enabled. Disabling holds the current pose.
    virtual Status setEnabled(bool enabled) = 0;
    // Non-blocking: hands the newest command to the driver's I/O. Rejected while disabled,
    // faulted or disconnected, and when the pose is not finite.
    virtual Status send(const RobotCommand& command) = 0;
    // Immediate stop: the robot decelerates to rest at its limits, drops any pending command
    // and disables itself. Safe to call from any thread, at any time.
    virtual void stopNow() = 0;
    virtual RobotState state() const = 0;  // the newest state
    // The link to the controller, for the operator (allocates: not for the control tick).
    virtual RobotLinkStatus linkStatus() const { return {}; }
    virtual std::string describe() const = 0;
    virtual std::optional<RobotCapabilities> capabilities() const { return std::nullopt; }
    virtual void setErrorHandler(std::function<void(const std::string&)> handler) = 0;
};

}  // namespace vgr
