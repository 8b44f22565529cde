#include "core/control/SafetyLimits.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <utility>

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
    json doc;
    try {
        doc = json::parse(jsonText);
    } catch (const json::parse_error& e) {
        return Result<SafetyLimits>::failure(sourceName + ": not valid JSON: " + e.what());
    }
    if (!doc.is_object())
        return Result<SafetyLimits>::failure(sourceName + ": expected a JSON object at the top");
    SafetyLimits l;
    std::string problem;
    forEachScalar(l, [&](const char* key, double& v) {
        const auto it = doc.find(key);
        if (it == doc.end() || !problem.empty()) return;
        if (!it->is_number()) {
            problem = std::string(key) + ": expected a number, got " + it->dump();
            return;
        }
        v = it->get<double>();
    });
    if (problem.empty()) {
        if (const auto ws = doc.find("workspace"); ws != doc.end()) {
            for (auto [key, vec] : {std::pair{"min", &l.workspaceMin}, {"max", &l.workspaceMax}}) {
                const auto it = ws->find(key);
                if (it == ws->end()) continue;
                if (!it->is_array() || it->size() != 3 || !(*it)[0].is_number() ||
                    !(*it)[1].is_number() || !(*it)[2].is_number()) {
                    problem = std::string("workspace.") + key + ": expected [x, y, z] in mm";
                    break;
                }
                *vec = Eigen::Vector3d((*it)[0].get<double>(), (*it)[1].get<double>(),
                                       (*it)[2].get<double>());
            }
        }
    }
    if (!problem.empty()) return Result<SafetyLimits>::failure(sourceName + ": " + problem);
    if (Status s = validate(l, sourceName); !s) return Result<SafetyLimits>::failure(s.message());
    return l;
}

std::string safetyLimitsToJson(const SafetyLimits& limits) {
    SafetyLimits l = limits;
    json doc = json::object();
    forEachScalar(l, [&](const char* key, double& v) { doc[key] = v; });
    doc["workspace"] = {{"min", {l.workspaceMin.x(), l.workspaceMin.y(), l.workspaceMin.z()}},
                        {"max", {l.workspaceMax.x(), l.workspaceMax.y(), l.workspaceMax.z()}}};
    return doc.dump(2) + "\n";
}

}  // namespace vgr
