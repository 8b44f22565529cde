// A tracking scene: one printed target, its motion, identical twins beside its path, occluders
// above it, a plain or printed table.

#include "drivers/sim/ObjectMotion.h"
#include "drivers/sim/Scene.h"

#include "tools/campaign/SceneParts.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vgr::campaign {

namespace {

using nlohmann::json;
constexpr double kDeg = std::numbers::pi / 180.0;

enum class MotionDraw { Static, Loop, TurningPath, Turntable, Spin, Actuator };
const char* motionName(MotionDraw m) {
    switch (m) {
        case MotionDraw::Static:
            return "static";
        case MotionDraw::Loop:
            return "loop";
        case MotionDraw::TurningPath:
            return "turning-path";
        case MotionDraw::Turntable:
            return "turntable";
        case MotionDraw::Spin:
            return "spin";
        case MotionDraw::Actuator:
            return "actuator";
    }
    return "?";
}

struct TargetLook {
    std::string shape;    // "plate" or "disc" in the file
    std::string outline;  // rect, square, disc
    double lengthMm = 100.0, widthMm = 100.0, thicknessMm = 3.0;
    int patternSeed = 1;
    double blockMm = 3.0;
    // The radius of the circle around its outline: how close another object may come.
    double reachMm() const { return 0.5 * std::hypot(lengthMm, widthMm); }
};

TargetLook drawLook(CampaignRandom& rng, const CameraDraw& camera, double standoffMm) {
    TargetLook t;
    const int outline = rng.integer(0, 2);
    if (outline == 0) {
        t.outline = "rect";
        t.lengthMm = rng.uniform(80.0, 200.0);
        t.widthMm = rng.uniform(60.0, t.lengthMm / 1.2);
    } else if (outline == 1) {
        t.outline = "square";
        t.lengthMm = t.widthMm = rng.uniform(60.0, 200.0);
    } else {
        t.outline = "disc";
        t.lengthMm = t.widthMm = rng.uniform(60.0, 200.0);
    }
    t.shape = outline == 2 ? "disc" : "plate";
    t.thicknessMm = rng.uniform(2.0, 8.0);
    t.patternSeed = rng.integer(1, 100000);
    // Blocks of 3 to 5 pixels at the standoff: the stereo window (5 px) finds contrast in them.
    t.blockMm = std::clamp(camera.blockForPixels(rng.uniform(3.0, 5.0), standoffMm), 0.5, 50.0);
    return t;
}

json lookJson(const TargetLook& t, const std::string& name) {
    return json{{"name", name},
                {"shape", t.shape},
                {"surface", "printed"},
                {"size_mm", {t.lengthMm, t.widthMm, t.thicknessMm}},
                {"pattern_seed", t.patternSeed},
                {"pattern_block_mm", t.blockMm}};
}

// The target's motion around `centre`; fills the object's motion (and its position where the
// motion does not fix it).
void drawMotion(CampaignRandom& rng, MotionDraw kind, const Eigen::Vector2d& centre, json& object) {
    switch (kind) {
        case MotionDraw::Static:
            object["position_mm"] = {centre.x(), centre.y()};
            return;
        case MotionDraw::Loop: {
            // An ellipse of six waypoints, travelled at a constant speed, the yaw kept.
            const double a = rng.uniform(80.0, 200.0), b = rng.uniform(80.0, 200.0);
            const double turn = rng.angleRad();
            json points = json::array();
            for (int k = 0; k < 6; ++k) {
                const double u = k * std::numbers::pi / 3.0;
                const Eigen::Vector2d e(a * std::cos(u), b * std::sin(u));
                const Eigen::Vector2d p =
                    centre + Eigen::Vector2d(std::cos(turn) * e.x() - std::sin(turn) * e.y(),
                                             std::sin(turn) * e.x() + std::cos(turn) * e.y());
                points.push_back({p.x(), p.y()});
            }
            object["motion"] = {{"kind", "scripted_path"},
                                {"waypoints_mm", points},
                                {"speed_mm_s", rng.uniform(20.0, 300.0)}};
            return;
        }
        case MotionDraw::TurningPath: {
            // A circle the target faces along: it turns at speed / radius.
            const double yawRate = rng.uniform(10.0, 60.0) * kDeg;
            const double radius = rng.uniform(100.0, 250.0);
            const double speed = std::min(300.0, yawRate * radius);
            json points = json::array();
            for (int k = 0; k < 8; ++k) {
                const double u = k * std::numbers::pi / 4.0;
                points.push_back(
                    {centre.x() + radius * std::cos(u), centre.y() + radius * std::sin(u)});
            }
            object["motion"] = {{"kind", "scripted_path"},
                                {"waypoints_mm", points},
                                {"speed_mm_s", speed},
                                {"align_with_path", true}};
            return;
        }
        case MotionDraw::Turntable:
        case MotionDraw::Spin: {
            const double yawRate = rng.uniform(kind == MotionDraw::Spin ? 10.0 : 6.0, 60.0) * kDeg;
            const double radius = kind == MotionDraw::Spin
                                      ? 0.0
                                      : std::min(rng.uniform(60.0, 250.0), 300.0 / yawRate);
            object["motion"] = {{"kind", "turntable"},
                                {"center_mm", {centre.x(), centre.y()}},
                                {"radius_mm", radius},
                                {"period_s", 2.0 * std::numbers::pi / yawRate},
                                {"phase_deg", rng.uniform(-180.0, 180.0)},
                                {"clockwise", rng.chance(0.5)}};
            return;
        }
        case MotionDraw::Actuator: {
            const double stroke = rng.uniform(80.0, 300.0);
            const double peakSpeed = rng.uniform(30.0, 300.0);
            const double direction = rng.uniform(-180.0, 180.0);
            const double incline = rng.uniform(0.0, 30.0);
            // Retracted half a stroke before the centre, so the stroke is centred on it.
            const Eigen::Vector2d dir(std::cos(direction * kDeg), std::sin(direction * kDeg));
            const Eigen::Vector2d start = centre - 0.5 * stroke * std::cos(incline * kDeg) * dir;
            object["position_mm"] = {start.x(), start.y()};
            object["motion"] = {{"kind", "linear_actuator"},
                                {"stroke_mm", stroke},
                                {"period_s", std::numbers::pi * stroke / peakSpeed},
                                {"direction_deg", direction},
                                {"incline_deg", incline}};
            return;
        }
    }
}

// The target's poses over the run, from the simulator's own motion model.
struct Sweep {
    std::vector<Eigen::Vector3d> positions;
    double peakSpeedMmS = 0.0;
    double peakYawRateDegS = 0.0;
    double topZMaxMm = 0.0;
};

Sweep sweepOf(const json& object, double durationS) {
    const json probe{{"name", "probe"}, {"objects", json::array({object})}};
    const auto scene = sim::parseScene(probe.dump(), "campaign target");
    if (!scene.ok()) throw std::runtime_error(scene.error());
    const sim::ObjectMotionModel model(scene->objects.front());
    Sweep s;
    constexpr double kStepS = 0.02;
    double lastYaw = 0.0;
    for (double t = 0.0; t <= durationS + 1e-9; t += kStepS) {
        const sim::ObjectState state = model.at(t);
        s.positions.push_back(state.pose.translation());
        s.peakSpeedMmS = std::max(s.peakSpeedMmS, state.velocityMmS.norm());
        s.topZMaxMm = std::max(s.topZMaxMm, state.pose.translation().z());
        const Eigen::Vector3d x = state.pose.linear().col(0);
        const double yaw = std::atan2(x.y(), x.x());
        if (t > 0.0) {
            const double d = std::remainder(yaw - lastYaw, 2.0 * std::numbers::pi);
            s.peakYawRateDegS = std::max(s.peakYawRateDegS, std::abs(d) / kStepS / kDeg);
        }
        lastYaw = yaw;
    }
    return s;
}

double clearanceToSweep(const Sweep& sweep, const Eigen::Vector2d& p) {
    double best = 1e9;
    for (const auto& q : sweep.positions) best = std::min(best, (q.head<2>() - p).norm());
    return best;
}

}  // namespace

void buildTrackingScene(CampaignRandom& rng, const CameraDraw& camera,
                        const GeneratorSettings& settings, CampaignScene& out) {
    out.contour = false;
    out.durationS = settings.trackDurationS;
    out.standoffMm = rng.uniform(450.0, 750.0);
    const MotionDraw motion = static_cast<MotionDraw>(rng.integer(0, 5));
    const TargetLook look = drawLook(rng, camera, out.standoffMm);
    const bool printedTable = rng.chance(0.3);
    double mountMm = rng.chance(0.5) ? 0.0 : rng.uniform(5.0, 120.0);
    // On a printed table the target must stand out of it in depth: by ten times the depth noise
    // at the standoff, and 15 mm at least.
    if (printedTable) {
        const double needMm = std::max(15.0, 10.0 * camera.depthNoiseMm(out.standoffMm));
        mountMm = std::max(mountMm, needMm - look.thicknessMm);
    }
    // Tilt up to 30 degrees about a drawn direction in the table plane; a third are flat.
    const double tiltDeg = rng.chance(1.0 / 3.0) ? 0.0 : rng.uniform(0.0, 30.0);
    const double tiltDirection = rng.angleRad();
    // A tilted object stands on a support high enough that its low edge clears the table.
    mountMm = std::max(mountMm, look.reachMm() * std::sin(tiltDeg * kDeg) + 2.0);

    json target = lookJson(look, "target");
    target["mount_height_mm"] = mountMm;
    target["yaw_deg"] = rng.uniform(-180.0, 180.0);
    target["roll_deg"] = tiltDeg * std::cos(tiltDirection);
    target["pitch_deg"] = tiltDeg * std::sin(tiltDirection);
    // The robot must reach the tool's place over the whole motion: the target's sweep, and the
    // tool's sideways offset of standoff * sin(tilt) over a tilted target, inside the workspace.
    const double toolOffsetMm = out.standoffMm * std::sin(tiltDeg * kDeg) + 30.0;
    Sweep sweep;
    for (int attempt = 0;; ++attempt) {
        const Eigen::Vector2d centre(rng.uniform(450.0, 750.0), rng.uniform(-200.0, 200.0));
        drawMotion(rng, motion, centre, target);
        sweep = sweepOf(target, out.durationS);
        // A path through a few waypoints turns faster than its circle where it bends most:
        // slowed so that it keeps the 60 deg/s.
        constexpr double kMaxYawRateDegS = 60.0;
        if (sweep.peakYawRateDegS > kMaxYawRateDegS && target["motion"].contains("speed_mm_s")) {
            target["motion"]["speed_mm_s"] = target["motion"]["speed_mm_s"].get<double>() * 0.98 *
                                             kMaxYawRateDegS / sweep.peakYawRateDegS;
            sweep = sweepOf(target, out.durationS);
        }
        bool reachable = true;
        for (const auto& p : sweep.positions)
            reachable = reachable && p.x() - toolOffsetMm >= kWorkspaceMinMm.x() &&
                        p.x() + toolOffsetMm <= kWorkspaceMaxMm.x() &&
                        p.y() - toolOffsetMm >= kWorkspaceMinMm.y() &&
                        p.y() + toolOffsetMm <= kWorkspaceMaxMm.y();
        if (reachable) break;
        if (attempt == 100)
            throw std::runtime_error("no reachable motion drawn for scene " + out.id);
    }
    const Eigen::Vector3d start = sweep.positions.front();

    json objects = json::array({target});
    // Identical twins (same print, size and shape), static beside the path, 30 mm clear of the
    // target's sweep, most of them near enough to be in view.
    int twins = 0;
    if (rng.chance(0.5)) {
        const int wanted = rng.integer(2, 8) - 1;
        std::vector<Eigen::Vector2d> placed;
        for (int k = 0; k < wanted; ++k) {
            for (int attempt = 0; attempt < 200; ++attempt) {
                const double a = rng.angleRad();
                const double r = rng.uniform(2.0 * look.reachMm() + 30.0, 420.0);
                const Eigen::Vector2d p =
                    start.head<2>() + r * Eigen::Vector2d(std::cos(a), std::sin(a));
                if (clearanceToSweep(sweep, p) < 2.0 * look.reachMm() + 30.0) continue;
                bool apart = true;
                for (const auto& q : placed)
                    apart = apart && (q - p).norm() > 2.0 * look.reachMm() + 10.0;
                if (!apart || p.x() < 150.0 || p.x() > 1050.0 || std::abs(p.y()) > 450.0) continue;
                json twin = lookJson(look, "twin-" + std::to_string(k + 1));
                twin["position_mm"] = {p.x(), p.y()};
                twin["yaw_deg"] = rng.uniform(-180.0, 180.0);
                twin["mount_height_mm"] = rng.chance(0.5) ? mountMm : 0.0;
                objects.push_back(twin);
                placed.push_back(p);
                ++twins;
                break;
            }
        }
    }
    // Occluders: plates on supports above the target's path (not above its start: the operator
    // clicks it there), between 60 mm above it and 200 mm below the camera.
    int occluders = 0;
    double largestOccluderMm = 0.0;
    if (motion != MotionDraw::Static && motion != MotionDraw::Spin && rng.chance(0.35)) {
        const int wanted = rng.integer(1, 2);
        for (int k = 0; k < wanted; ++k) {
            const double ox = rng.uniform(40.0, 250.0), oy = rng.uniform(40.0, 250.0);
            const double reach = 0.5 * std::hypot(ox, oy);
            std::vector<Eigen::Vector3d> candidates;
            for (const auto& p : sweep.positions)
                if ((p - start).head<2>().norm() > look.reachMm() + reach + 30.0)
                    candidates.push_back(p);
            if (candidates.empty()) break;
            const Eigen::Vector3d over = rng.pick(candidates);
            const double above = rng.uniform(60.0, std::max(60.0, out.standoffMm - 200.0));
            constexpr double kThicknessMm = 3.0;
            json occluder{{"name", "occluder-" + std::to_string(k + 1)},
                          {"size_mm", {ox, oy, kThicknessMm}},
                          {"position_mm",
                           {over.x() + rng.uniform(-0.3, 0.3) * look.reachMm(),
                            over.y() + rng.uniform(-0.3, 0.3) * look.reachMm()}},
                          {"yaw_deg", rng.uniform(-180.0, 180.0)},
                          {"mount_height_mm", sweep.topZMaxMm + above - kThicknessMm},
                          {"pattern_seed", look.patternSeed + 1 + k},
                          {"pattern_block_mm", look.blockMm},
                          {"surface", rng.chance(0.5) ? "printed" : "plain"}};
            objects.push_back(occluder);
            ++occluders;
            largestOccluderMm = std::max({largestOccluderMm, ox, oy});
        }
    }

    json table{{"height_mm", 0.0},
               {"size_mm", {1600, 1200}},
               {"center_mm", {600, 0}},
               {"surface", printedTable ? "printed" : "plain"}};
    if (printedTable) table["pattern_seed"] = rng.integer(0, 100000);
    out.scene = json{{"table", table},
                     {"camera", camera.toJson()},
                     {"robot", robotLookingDown(start + Eigen::Vector3d(0.0, 0.0, out.standoffMm))},
                     {"objects", objects},
                     {"defaults", {{"track_target", "target"}}}};

    out.peakSpeedMmS = sweep.peakSpeedMmS;
    out.sceneClass = std::string(motionName(motion)) + "/" + look.outline;
    if (twins > 0) out.sceneClass += "/twins";
    if (occluders > 0) out.sceneClass += "/occluded";
    if (printedTable) out.sceneClass += "/printed-table";
    out.parameters = {{"speed_mm_s", sweep.peakSpeedMmS},
                      {"yaw_rate_deg_s", sweep.peakYawRateDegS},
                      {"tilt_deg", tiltDeg},
                      {"size_mm", look.lengthMm},
                      {"twins", static_cast<double>(twins + 1)},
                      {"occluders", static_cast<double>(occluders)},
                      {"occluder_mm", largestOccluderMm},
                      {"standoff_mm", out.standoffMm}};
    const auto cameraFigures = camera.parameters();
    out.parameters.insert(out.parameters.end(), cameraFigures.begin(), cameraFigures.end());
}

}  // namespace vgr::campaign
