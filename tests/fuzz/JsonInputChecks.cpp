// Fuzz checks of the JSON inputs: scene, gain profile, limits, cell file, recording session.

#include "app/CellFile.h"
#include "core/control/PidGains.h"
#include "core/control/SafetyLimits.h"
#include "core/recording/RecordingSessionFile.h"
#include "drivers/sim/ObjectMotion.h"
#include "drivers/sim/Scene.h"

#include "FuzzTargets.h"
#include "FuzzVerdicts.h"

namespace vgr::fuzz {

namespace {

std::string judgeGains(const GainProfile& profile) {
    if (auto p = finite(profile.rateHz, "gain profile rate"); !p.empty()) return p;
    for (Axis axis : kAllAxes) {
        const PidGains& g = profile[axis];
        for (double v :
             {g.kp, g.ki, g.kd, g.derivativeFilterS, g.outputLimit, g.rateLimit, g.setpointWeight})
            if (!std::isfinite(v) || v < 0.0)
                return "accepted a gain that is negative or not finite";
    }
    return {};
}

std::string judgeLimits(const SafetyLimits& l) {
    if (auto s = validate(l, kSourceName); !s)
        return "accepted limits that validate refuses: " + s.message();
    for (double v :
         {l.maxLinearSpeed, l.maxAngularSpeed, l.maxLinearAcceleration, l.maxAngularAcceleration,
          l.maxLinearStepPerTick, l.maxAngularStepPerTick, l.observationHoldAgeS,
          l.observationStopAgeS, l.robotStateHoldAgeS, l.robotStateStopAgeS, l.targetLossHoldS,
          l.targetLossStopAfterS, l.predictionFollowMaxS})
        if (auto p = finite(v, "limit"); !p.empty()) return p;
    if (auto p = finite(l.workspaceMin, "workspace corner"); !p.empty()) return p;
    return finite(l.workspaceMax, "workspace corner");
}

}  // namespace

std::string checkSceneJson(const std::uint8_t* data, std::size_t size) {
    const auto scene = sim::parseScene(asText(data, size), kSourceName);
    if (!scene) return judgeRefusal(scene.error());
    const sim::Scene& s = scene.value();
    if (auto p = finite(s.tableHeightMm, "table height"); !p.empty()) return p;
    if (auto p = finite(s.camera.focalPx, "focal length"); !p.empty()) return p;
    if (!(s.camera.fps > 0.0) || s.camera.width <= 0 || s.camera.height <= 0)
        return "accepted a camera without size or frame rate";
    // Every object's motion, evaluated where the simulator would: a NaN here moves the target
    // the tracker follows, and so the robot.
    for (const sim::SceneObject& object : s.objects) {
        if (auto p = finite(object.sizeMm, "object size"); !p.empty()) return p;
        const sim::ObjectMotionModel motion(object);
        for (double t : {0.0, 0.37, 12.5, 3600.0}) {
            const sim::ObjectState state = motion.at(t);
            if (auto p = finite(state.pose.matrix(), "object pose"); !p.empty())
                return p + " (object '" + object.name + "' at t = " + std::to_string(t) + " s)";
            if (auto p = finite(state.velocityMmS, "object velocity"); !p.empty())
                return p + " (object '" + object.name + "' at t = " + std::to_string(t) + " s)";
        }
    }
    return {};
}

std::string checkGainProfileJson(const std::uint8_t* data, std::size_t size) {
    const auto profile = parseGainProfile(asText(data, size), kSourceName);
    if (!profile) return judgeRefusal(profile.error());
    return judgeGains(profile.value());
}

std::string checkLimitsJson(const std::uint8_t* data, std::size_t size) {
    const auto limits = parseSafetyLimits(asText(data, size), kSourceName);
    if (!limits) return judgeRefusal(limits.error());
    return judgeLimits(limits.value());
}

std::string checkCellFile(const std::uint8_t* data, std::size_t size) {
    // Relative paths in the cell resolve against a folder that does not exist, so that a file
    // the cell names is answered as missing rather than read from wherever the fuzzer runs.
    const auto cell = app::parseCellFile(asText(data, size), kSourceName, "/nonexistent-cell-dir");
    if (!cell) return judgeRefusal(cell.error());
    const app::CellFile& c = cell.value();
    if (c.gains)
        if (auto p = judgeGains(*c.gains); !p.empty()) return p;
    if (c.motionLimits)
        if (auto p = judgeLimits(*c.motionLimits); !p.empty()) return p;
    if (c.watchdog)
        if (auto p = judgeLimits(*c.watchdog); !p.empty()) return p;
    if (c.robotLatencyS)
        if (auto p = finite(*c.robotLatencyS, "robot latency"); !p.empty()) return p;
    if (const auto mount = c.cameraInTool())
        if (auto p = finite(mount->matrix(), "camera mount"); !p.empty()) return p;
    return {};
}

std::string checkRecordingSession(const std::uint8_t* data, std::size_t size) {
    const auto camera = parseRecordedCamera(asText(data, size), kSourceName);
    if (!camera) return judgeRefusal(camera.error());
    const Intrinsics& k = camera.value().intrinsics;
    if (k.width <= 0 || k.height <= 0) return "accepted a camera without size";
    if (!(k.fx > 0.0 && k.fy > 0.0 && std::isfinite(k.fx) && std::isfinite(k.fy)))
        return "accepted a focal length that is not positive and finite";
    if (auto p = finite(k.cx + k.cy + k.baselineMm, "principal point or baseline"); !p.empty())
        return p;
    const double fps = camera.value().fps;
    if (!(fps > 0.0 && fps < 1000.0)) return "accepted a frame rate outside (0, 1000)";
    return {};
}

}  // namespace vgr::fuzz
