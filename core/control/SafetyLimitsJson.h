#pragma once
// Safety limits as JSON, read with the one configuration reader (core/common/JsonReader.h). A
// limits file holds both groups at its top level; a cell file keeps them apart, the motion
// limits in "limits" and the watchdog and target-loss times in "watchdog".

#include "core/common/JsonReader.h"
#include "core/control/SafetyLimits.h"

#include <nlohmann/json.hpp>

namespace vgr {

// workspace, speeds, accelerations and steps per tick; absent keys keep what `limits` holds.
void readMotionLimits(JsonReader& reader, SafetyLimits& limits);
// observation and robot-state hold and stop ages, target-loss times, prediction following.
void readWatchdogTimes(JsonReader& reader, SafetyLimits& limits);
nlohmann::json motionLimitsJson(const SafetyLimits& limits);
nlohmann::json watchdogTimesJson(const SafetyLimits& limits);

}  // namespace vgr
