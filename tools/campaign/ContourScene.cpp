// A contour scene: two points on a surface (a model car, a tilted plate), in any direction, and
// the camera and robot both tasks share.

#include "core/geometry/Pose.h"
#include "drivers/sim/CarBody.h"

#include "tools/campaign/SceneParts.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vgr::campaign {

namespace {

using nlohmann::json;
constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

nlohmann::json CameraDraw::toJson() const {
    return json{{"width", width},
                {"height", height},
                {"focal_px", focalPx},
                {"baseline_mm", baselineMm},
                {"fps", fps},
                {"disparity_noise_px", disparityNoisePx},
                {"delivery_latency_s", latencyS}};
}

CameraDraw drawCamera(CampaignRandom& rng) {
    CameraDraw c;
    static const std::vector<std::pair<int, int>> kResolutions{
        {512, 384}, {640, 480}, {800, 600}, {1024, 768}};
    const auto [w, h] = rng.pick(kResolutions);
    c.width = w;
    c.height = h;
    // A horizontal field of view of 35 to 60 degrees.
    c.focalPx = 0.5 * w / std::tan(0.5 * rng.uniform(35.0, 60.0) * kDeg);
    c.baselineMm = rng.uniform(60.0, 120.0);
    static const std::vector<double> kFrameRates{15.0, 20.0, 25.0, 30.0, 30.0, 60.0};
    c.fps = rng.pick(kFrameRates);
    c.latencyS = rng.uniform(0.0, 0.05);
    c.disparityNoisePx = rng.uniform(0.03, 0.2);
    return c;
}

std::vector<SceneParameter> CameraDraw::parameters() const {
    return {{"width_px", static_cast<double>(width)},
            {"focal_px", focalPx},
            {"fps", fps},
            {"latency_ms", latencyS * 1000.0},
            {"noise_px", disparityNoisePx}};
}

nlohmann::json robotLookingDown(const Eigen::Vector3d& toolMm) {
    return json{
        {"initial_tool",
         {{"position_mm", {toolMm.x(), toolMm.y(), toolMm.z()}}, {"rpy_deg", {180, 0, -90}}}},
        {"workspace_min_mm", {kWorkspaceMinMm.x(), kWorkspaceMinMm.y(), kWorkspaceMinMm.z()}},
        {"workspace_max_mm", {kWorkspaceMaxMm.x(), kWorkspaceMaxMm.y(), kWorkspaceMaxMm.z()}}};
}

void buildContourScene(CampaignRandom& rng, const CameraDraw& camera,
                       const GeneratorSettings& settings, CampaignScene& out) {
    out.contour = true;
    out.standoffMm = rng.uniform(300.0, 450.0);
    const bool car = rng.chance(0.6);
    const Eigen::Vector2d centre(rng.uniform(520.0, 680.0), rng.uniform(-100.0, 100.0));
    const double yaw = rng.uniform(-180.0, 180.0);
    const double blockMm =
        std::clamp(camera.blockForPixels(rng.uniform(3.0, 5.0), out.standoffMm), 0.5, 50.0);
    json object{{"name", "surface"},
                {"surface", "printed"},
                {"yaw_deg", yaw},
                {"position_mm", {centre.x(), centre.y()}},
                {"pattern_seed", rng.integer(1, 100000)},
                {"pattern_block_mm", blockMm}};
    Eigen::Vector3d size;
    double tiltDeg = 0.0, mountMm = 0.0, tiltDirection = 0.0;
    if (car) {
        size = {rng.uniform(320.0, 460.0), rng.uniform(150.0, 200.0), rng.uniform(90.0, 140.0)};
        object["shape"] = "car";
    } else {
        size = {rng.uniform(250.0, 400.0), rng.uniform(200.0, 300.0), 5.0};
        tiltDeg = rng.uniform(0.0, 30.0);
        tiltDirection = rng.angleRad();
        // High enough that its low edge stays 10 mm above the table.
        mountMm = 0.5 * size.head<2>().norm() * std::sin(tiltDeg * kDeg) + 10.0;
        object["roll_deg"] = tiltDeg * std::cos(tiltDirection);
        object["pitch_deg"] = tiltDeg * std::sin(tiltDirection);
        object["mount_height_mm"] = mountMm;
    }
    object["size_mm"] = {size.x(), size.y(), size.z()};
    const Pose pose = car ? poseFromXyzRpy(centre.x(), centre.y(), 0.0, 0.0, 0.0, yaw * kDeg)
                          : poseFromXyzRpy(centre.x(), centre.y(), mountMm + size.z(),
                                           tiltDeg * std::cos(tiltDirection) * kDeg,
                                           tiltDeg * std::sin(tiltDirection) * kDeg, yaw * kDeg);
    // On the surface: the car's height field, or the plate's top face; the points stay on the
    // car's top (its middle 60 % across, 84 % along) and inside 80 % of the plate.
    const auto onSurface = [&](const Eigen::Vector2d& local) {
        const double z = car ? sim::CarBody::shapeHeight(local.x(), local.y(), size) : 0.0;
        return Eigen::Vector3d(pose * Eigen::Vector3d(local.x(), local.y(), z));
    };
    const Eigen::Vector2d inner = car ? Eigen::Vector2d(0.42 * size.x(), 0.3 * size.y())
                                      : Eigen::Vector2d(0.4 * size.x(), 0.4 * size.y());
    const double direction = rng.angleRad();
    const Eigen::Vector2d along(std::cos(direction), std::sin(direction));
    // The longest path in that direction through the middle, then a drawn share of it.
    double reach = 1e9;
    for (int k = 0; k < 2; ++k)
        if (std::abs(along[k]) > 1e-9) reach = std::min(reach, inner[k] / std::abs(along[k]));
    double lengthMm = std::clamp(rng.uniform(0.5, 1.0) * 2.0 * reach, 60.0, 300.0);
    const double slack = std::max(0.0, reach - 0.5 * lengthMm);
    Eigen::Vector2d mid = rng.uniform(-1.0, 1.0) * slack * along;
    Eigen::Vector3d startMm, endMm, toolMm;
    // Both points in view from the start, 40 px inside the image; the tool at least 150 mm
    // farther than the standoff. A path that needs the tool above the workspace is shortened.
    for (int attempt = 0; attempt < 20; ++attempt) {
        startMm = onSurface(mid - 0.5 * lengthMm * along);
        endMm = onSurface(mid + 0.5 * lengthMm * along);
        const Eigen::Vector3d midMm = 0.5 * (startMm + endMm);
        const double halfImagePx = 0.5 * std::min(camera.width, camera.height) - 40.0;
        const double halfPathMm = 0.5 * (endMm - startMm).head<2>().norm() + 10.0;
        const double heightMm =
            std::max(out.standoffMm + 150.0, halfPathMm * camera.focalPx / halfImagePx);
        toolMm = Eigen::Vector3d(midMm.x(), midMm.y(), std::max(startMm.z(), endMm.z()) + heightMm);
        if (toolMm.z() <= 1350.0) break;
        lengthMm *= 0.8;
        mid *= 0.8;
    }

    out.durationS = lengthMm / settings.contourSpeedMmS + settings.contourExtraS;
    out.scene = json{{"table",
                      {{"height_mm", 0.0},
                       {"size_mm", {1600, 1200}},
                       {"center_mm", {600, 0}},
                       {"surface", "plain"}}},
                     {"camera", camera.toJson()},
                     {"robot", robotLookingDown(toolMm)},
                     {"objects", json::array({object})},
                     {"defaults",
                      {{"track_target", "surface"},
                       {"contour_start_mm", {startMm.x(), startMm.y(), startMm.z()}},
                       {"contour_end_mm", {endMm.x(), endMm.y(), endMm.z()}}}}};
    out.sceneClass = std::string("contour/") + (car ? "car" : "tilted-plate");
    out.peakSpeedMmS = 0.0;
    out.parameters = {{"path_mm", (endMm - startMm).norm()},
                      {"direction_deg", direction / kDeg},
                      {"tilt_deg", tiltDeg},
                      {"standoff_mm", out.standoffMm}};
    const auto cameraFigures = camera.parameters();
    out.parameters.insert(out.parameters.end(), cameraFigures.begin(), cameraFigures.end());
}

}  // namespace vgr::campaign
