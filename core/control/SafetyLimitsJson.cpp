#include "core/control/SafetyLimitsJson.h"

namespace vgr {

namespace {

using nlohmann::json;

// Reads `key` as a later bound that must not be below `earlier` (a stop age after a hold age).
void notBelow(JsonReader& r, const char* key, double value, const char* earlierKey,
              double earlier) {
    if (r.has(key) || r.has(earlierKey)) {
        if (value < earlier)
            r.errors().add(r.childPath(key),
                           std::string("out of range: must not be below ") + earlierKey);
    }
}

}  // namespace

void readMotionLimits(JsonReader& r, SafetyLimits& l) {
    const NumberRange positive = NumberRange::positive();
    if (const json* ws = r.child("workspace");
        ws && JsonReader::expectObject(*ws, r.childPath("workspace"), r.errors())) {
        JsonReader w(*ws, r.childPath("workspace"), r.errors());
        l.workspaceMin = w.vector3("min", l.workspaceMin, NumberRange::any());
        l.workspaceMax = w.vector3("max", l.workspaceMax, NumberRange::any());
        w.rejectUnknownKeys();
        for (int i = 0; i < 3; ++i) {
            if (l.workspaceMin[i] >= l.workspaceMax[i])
                r.errors().add(w.childPath("max") + "[" + std::to_string(i) + "]",
                               "out of range: must be greater than " + w.childPath("min") + "[" +
                                   std::to_string(i) + "]");
        }
    }
    l.maxLinearSpeed = r.number("maxLinearSpeed", l.maxLinearSpeed, positive);
    l.maxAngularSpeed = r.number("maxAngularSpeed", l.maxAngularSpeed, positive);
    l.maxLinearAcceleration = r.number("maxLinearAcceleration", l.maxLinearAcceleration, positive);
    l.maxAngularAcceleration =
        r.number("maxAngularAcceleration", l.maxAngularAcceleration, positive);
    l.maxLinearStepPerTick = r.number("maxLinearStepPerTick", l.maxLinearStepPerTick, positive);
    l.maxAngularStepPerTick = r.number("maxAngularStepPerTick", l.maxAngularStepPerTick, positive);
}

void readWatchdogTimes(JsonReader& r, SafetyLimits& l) {
    const NumberRange positive = NumberRange::positive();
    l.observationHoldAgeS = r.number("observationHoldAgeS", l.observationHoldAgeS, positive);
    l.observationStopAgeS = r.number("observationStopAgeS", l.observationStopAgeS, positive);
    l.robotStateHoldAgeS = r.number("robotStateHoldAgeS", l.robotStateHoldAgeS, positive);
    l.robotStateStopAgeS = r.number("robotStateStopAgeS", l.robotStateStopAgeS, positive);
    l.targetLossHoldS = r.number("targetLossHoldS", l.targetLossHoldS, positive);
    l.targetLossStopAfterS = r.number("targetLossStopAfterS", l.targetLossStopAfterS, positive);
    // 0: never follow the prediction, hold at once.
    l.predictionFollowMaxS =
        r.number("predictionFollowMaxS", l.predictionFollowMaxS, NumberRange::nonNegative());
    notBelow(r, "observationStopAgeS", l.observationStopAgeS, "observationHoldAgeS",
             l.observationHoldAgeS);
    notBelow(r, "robotStateStopAgeS", l.robotStateStopAgeS, "robotStateHoldAgeS",
             l.robotStateHoldAgeS);
    notBelow(r, "targetLossStopAfterS", l.targetLossStopAfterS, "targetLossHoldS",
             l.targetLossHoldS);
    if ((r.has("predictionFollowMaxS") || r.has("targetLossStopAfterS")) &&
        l.predictionFollowMaxS > l.targetLossStopAfterS)
        r.errors().add(r.childPath("predictionFollowMaxS"),
                       "out of range: must not be above targetLossStopAfterS");
}

json motionLimitsJson(const SafetyLimits& l) {
    return {{"workspace",
             {{"min", {l.workspaceMin.x(), l.workspaceMin.y(), l.workspaceMin.z()}},
              {"max", {l.workspaceMax.x(), l.workspaceMax.y(), l.workspaceMax.z()}}}},
            {"maxLinearSpeed", l.maxLinearSpeed},
            {"maxAngularSpeed", l.maxAngularSpeed},
            {"maxLinearAcceleration", l.maxLinearAcceleration},
            {"maxAngularAcceleration", l.maxAngularAcceleration},
            {"maxLinearStepPerTick", l.maxLinearStepPerTick},
            {"maxAngularStepPerTick", l.maxAngularStepPerTick}};
}

json watchdogTimesJson(const SafetyLimits& l) {
    return {{"observationHoldAgeS", l.observationHoldAgeS},
            {"observationStopAgeS", l.observationStopAgeS},
            {"robotStateHoldAgeS", l.robotStateHoldAgeS},
            {"robotStateStopAgeS", l.robotStateStopAgeS},
            {"targetLossHoldS", l.targetLossHoldS},
            {"targetLossStopAfterS", l.targetLossStopAfterS},
            {"predictionFollowMaxS", l.predictionFollowMaxS}};
}

}  // namespace vgr
