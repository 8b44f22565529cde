#include "core/control/SafetyLimits.h"

#include "core/control/SafetyLimitsJson.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace vgr {
namespace {

using nlohmann::json;

template <class Fn>
void forEachScalar(SafetyLimits& l, Fn&& fn) {
    fn("maxLinearSpeed", l.maxLinearSpeed);
    fn("maxAngularSpeed", l.maxAngularSpeed);
    fn("maxLinearAcceleration", l.maxLinearAcceleration);
    fn("maxAngularAcceleration", l.maxAngularAcceleration);
    fn("maxLinearStepPerTick", l.maxLinearStepPerTick);
    fn("maxAngularStepPerTick", l.maxAngularStepPerTick);
    fn("observationHoldAgeS", l.observationHoldAgeS);
    fn("observationStopAgeS", l.observationStopAgeS);
    fn("robotStateHoldAgeS", l.robotStateHoldAgeS);
    fn("robotStateStopAgeS", l.robotStateStopAgeS);
    fn("targetLossHoldS", l.targetLossHoldS);
    fn("targetLossStopAfterS", l.targetLossStopAfterS);
    fn("predictionFollowMaxS", l.predictionFollowMaxS);
}

}  // namespace

Status validate(const SafetyLimits& limits, const std::string& sourceName) {
    SafetyLimits l = limits;
    std::string problem;
    forEachScalar(l, [&](const char* key, double& v) {
        const bool mayBeZero = std::string(key) == "predictionFollowMaxS";  // 0: never follow
        if (problem.empty() && (!std::isfinite(v) || v < 0.0 || (v == 0.0 && !mayBeZero)))
            problem = std::string(key) + (mayBeZero ? ": must be a finite number >= 0"
                                                    : ": must be a finite number > 0");
    });
    if (problem.empty()) {
        for (int i = 0; i < 3; ++i) {
            if (!std::isfinite(l.workspaceMin[i]) || !std::isfinite(l.workspaceMax[i]) ||
                l.workspaceMin[i] >= l.workspaceMax[i]) {
                problem = "workspace: min must be below max on every axis (axis " +
                          std::to_string(i) + ")";
                break;
            }
        }
    }
    if (problem.empty() && l.observationStopAgeS < l.observationHoldAgeS)
        problem = "observationStopAgeS: must not be below observationHoldAgeS";
    if (problem.empty() && l.robotStateStopAgeS < l.robotStateHoldAgeS)
        problem = "robotStateStopAgeS: must not be below robotStateHoldAgeS";
    if (problem.empty() && l.targetLossStopAfterS < l.targetLossHoldS)
        problem = "targetLossStopAfterS: must not be below targetLossHoldS";
    if (problem.empty() && l.predictionFollowMaxS > l.targetLossStopAfterS)
        problem = "predictionFollowMaxS: must not be above targetLossStopAfterS";
    if (!problem.empty()) return Status::failure(sourceName + ": " + problem);
    return Status::success();
}

Result<SafetyLimits> parseSafetyLimits(const std::string& jsonText, const std::string& sourceName) {
    auto doc = parseJsonText(jsonText, sourceName);
    if (!doc) return Result<SafetyLimits>::failure(doc.error());
    JsonProblems problems(sourceName);
    SafetyLimits l;
    if (JsonReader::expectObject(doc.value(), "", problems)) {
        JsonReader r(doc.value(), "", problems);
        readMotionLimits(r, l);
        readWatchdogTimes(r, l);
        r.rejectUnknownKeys();
    }
    if (!problems.empty()) return Result<SafetyLimits>::failure(problems.joined());
    return l;
}

std::string safetyLimitsToJson(const SafetyLimits& limits) {
    json doc = motionLimitsJson(limits);
    doc.update(watchdogTimesJson(limits));
    return doc.dump(2) + "\n";
}

}  // namespace vgr
