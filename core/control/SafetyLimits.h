#pragma once
// The limits every robot command is held to (SafetyLimiter), and the staleness and target-loss
// timing (StalenessWatchdog, TargetLossPolicy). Loaded from JSON; every field is optional and
// keeps the default below when absent.

#include "core/common/Status.h"

#include <Eigen/Core>

#include <string>

namespace vgr {

struct SafetyLimits {
    // Workspace box of the tool position, base frame, mm.
    Eigen::Vector3d workspaceMin{-800.0, -800.0, 0.0};
    Eigen::Vector3d workspaceMax{800.0, 800.0, 1200.0};
    double maxLinearSpeed = 500.0;          // mm/s
    double maxAngularSpeed = 1.5;           // rad/s
    double maxLinearAcceleration = 4000.0;  // mm/s^2
    double maxAngularAcceleration = 15.0;   // rad/s^2
    double maxLinearStepPerTick = 10.0;     // mm, whatever the tick length
    double maxAngularStepPerTick = 0.03;    // rad
    // Watchdog: ages beyond which the controller holds, then stops (s).
    double observationHoldAgeS = 0.15;
    double observationStopAgeS = 1.0;
    double robotStateHoldAgeS = 0.05;
    double robotStateStopAgeS = 0.25;
    // Target loss: a short loss holds silently, a longer one is reported, then tracking stops.
    double targetLossHoldS = 0.2;
    double targetLossStopAfterS = 2.0;
    // A target hidden in full: the loops may follow the track's prediction for at most this
    // long after its last measurement, and only while the track is confident (a steady motion
    // model, a recent clean view); then they hold. 0 holds at once.
    double predictionFollowMaxS = 0.5;
};

// Checks the values, with the field at fault in the message.
Status validate(const SafetyLimits& limits, const std::string& sourceName);
Result<SafetyLimits> parseSafetyLimits(const std::string& jsonText, const std::string& sourceName);
std::string safetyLimitsToJson(const SafetyLimits& limits);

}  // namespace vgr
