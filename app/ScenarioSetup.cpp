#include "app/ScenarioSetup.h"

#include "drivers/sim/ObjectMotion.h"

#include <algorithm>

namespace vgr::app {

Result<sim::Scene> loadScenario(const AppOptions& options) {
    const std::string name = options.scenario.empty() ? kDefaultScenario : options.scenario;
    auto scene = sim::loadScene(name);
    if (!scene) return scene;
    sim::Scene& s = scene.value();

    auto findObject = [&](const std::string& objectName) {
        return std::find_if(s.objects.begin(), s.objects.end(),
                            [&](const sim::SceneObject& o) { return o.name == objectName; });
    };
    if (!options.targetName.empty()) {
        if (findObject(options.targetName) == s.objects.end()) {
            std::string known;
            for (const auto& o : s.objects) known += (known.empty() ? "" : ", ") + o.name;
            return Result<sim::Scene>::failure("--target '" + options.targetName + "': scene '" +
                                               s.name + "' has no such object (it has: " + known +
                                               ")");
        }
        if (options.targetName != s.defaults.trackTarget) {
            // As an operator would jog the robot over another object before clicking it: the
            // tool starts above where that object is at the start, as high above it as the
            // scene's start is above its own track target.
            const auto own = findObject(s.defaults.trackTarget);
            const Eigen::Vector3d other =
                sim::ObjectMotionModel(*findObject(options.targetName)).at(0.0).pose.translation();
            const double above = s.robot.initialToolInBase.translation().z() -
                                 (own != s.objects.end()
                                      ? sim::ObjectMotionModel(*own).at(0.0).pose.translation().z()
                                      : 0.0);
            s.robot.initialToolInBase.translation() =
                Eigen::Vector3d(other.x(), other.y(), other.z() + above);
        }
        s.defaults.trackTarget = options.targetName;
    }
    if (options.targetSpeedMmS) {
        auto it = findObject(s.defaults.trackTarget);
        if (it == s.objects.end() || it->motion.kind != sim::MotionKind::ScriptedPath)
            return Result<sim::Scene>::failure(
                "--target-speed: the target '" + s.defaults.trackTarget + "' of scene '" + s.name +
                "' does not move along a scripted path, so it has no speed to set");
        it->motion.speedMmS = *options.targetSpeedMmS;
    }
    return scene;
}

}  // namespace vgr::app
