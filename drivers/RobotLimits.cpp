#include "drivers/RobotLimits.h"

namespace vgr {

void limitsWithinArm(const RobotCapabilities& arm, double controlRateHz, SafetyLimits& limits) {
    constexpr double kMargin = 0.9;
    limits.workspaceMin = arm.workspaceMinMm;
    limits.workspaceMax = arm.workspaceMaxMm;
    limits.maxLinearSpeed = kMargin * arm.maxLinearSpeedMmS;
    limits.maxLinearAcceleration = kMargin * arm.maxLinearAccelMmS2;
    limits.maxAngularSpeed = kMargin * arm.maxAngularSpeedRadS;
    limits.maxAngularAcceleration = kMargin * arm.maxAngularAccelRadS2;
    limits.maxLinearStepPerTick = limits.maxLinearSpeed / controlRateHz;
}

}  // namespace vgr
