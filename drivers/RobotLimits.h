#pragma once
// The motion limits a cell takes from an arm that reports what it can do: the arm's workspace,
// and speeds and accelerations a tenth inside the arm's own, so that the controller, not the
// arm, is what limits a command. The application and the gain tuner derive them the same way.

#include "core/control/SafetyLimits.h"
#include "drivers/Robot.h"

namespace vgr {

// Sets the workspace, speed, acceleration and per-tick step fields of `limits` (the others,
// such as the watchdog ages, are left as they are).
void limitsWithinArm(const RobotCapabilities& arm, double controlRateHz, SafetyLimits& limits);

}  // namespace vgr
