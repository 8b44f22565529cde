// Scene files: JSON in mm, degrees and seconds, read into a Scene in mm and radians. Every
// problem is reported with the source, the field's JSON path and what is wrong; a scene with
// any problem is refused as a whole.

#include "core/common/JsonReader.h"
#include "core/stereo/StereoMatcherSettingsJson.h"
#include "drivers/sim/BuiltinScenes.h"
#include "drivers/sim/Scene.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

namespace vgr::sim {

namespace {

using nlohmann::json;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string indexed(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
}

void readTable(JsonReader& top, Scene& scene) {
    const json* node = top.child("table");
    if (!node || !JsonReader::expectObject(*node, "table", top.errors())) return;
    JsonReader r(*node, "table", top.errors());
    scene.tableHeightMm = r.number("height_mm", 0.0, NumberRange::closed(-2000.0, 2000.0));
    scene.tableSizeMm = r.vector2("size_mm", scene.tableSizeMm, NumberRange::positive());
    scene.tableCenterMm = r.vector2("center_mm", scene.tableCenterMm, NumberRange::any());
    scene.tableSurface =
        r.choice("surface", {"plain", "printed"}, 0) == 1 ? Surface::Printed : Surface::Plain;
    scene.tablePatternSeed = r.integer("pattern_seed", 0, NumberRange::closed(0, 1e9));
    r.rejectUnknownKeys();
}

void readCamera(JsonReader& top, CameraModel& cam) {
    const json* node = top.child("camera");
    if (!node || !JsonReader::expectObject(*node, "camera", top.errors())) return;
    JsonReader r(*node, "camera", top.errors());
    cam.width = r.integer("width", cam.width, NumberRange::closed(16, 4096));
    cam.height = r.integer("height", cam.height, NumberRange::closed(16, 4096));
    cam.focalPx = r.number("focal_px", cam.focalPx, NumberRange::closed(50.0, 20000.0));
    cam.baselineMm = r.number("baseline_mm", cam.baselineMm, {0.0, 1000.0, true, false});
    cam.fps = r.number("fps", cam.fps, {0.0, 240.0, true, false});
    cam.disparityNoisePx =
        r.number("disparity_noise_px", cam.disparityNoisePx, NumberRange::closed(0.0, 5.0));
    cam.falseMatchRate =
        r.number("false_match_rate", cam.falseMatchRate, NumberRange::closed(0.0, 0.1));
    cam.textureThreshold =
        r.number("texture_threshold", cam.textureThreshold, NumberRange::closed(0.0, 255.0));
    cam.deliveryLatencyS =
        r.number("delivery_latency_s", cam.deliveryLatencyS, NumberRange::closed(0.0, 1.0));
    cam.renderRight = r.boolean("render_right", cam.renderRight);
    // A pose given as position_mm and rpy_deg (both optional, default zero).
    const auto readPose = [&](const char* key, double maxShiftMm, double maxTurnDeg) {
        Pose pose = Pose::Identity();
        const std::string path = std::string("camera.") + key;
        const json* child = r.child(key);
        if (!child || !JsonReader::expectObject(*child, path, r.errors())) return pose;
        JsonReader p(*child, path, r.errors());
        const Eigen::Vector3d xyz = p.vector3("position_mm", Eigen::Vector3d::Zero(),
                                              NumberRange::closed(-maxShiftMm, maxShiftMm));
        const Eigen::Vector3d rpy = p.vector3("rpy_deg", Eigen::Vector3d::Zero(),
                                              NumberRange::closed(-maxTurnDeg, maxTurnDeg));
        p.rejectUnknownKeys();
        return poseFromXyzRpy(xyz.x(), xyz.y(), xyz.z(), rpy[0] * kDeg, rpy[1] * kDeg,
                              rpy[2] * kDeg);
    };
    cam.mount = readPose("mount", 1000.0, 180.0);
    cam.rightOffset = readPose("right_offset", 20.0, 5.0);
    const auto readDistortion = [&](const char* key, std::array<double, 5>& out) {
        // k1, k2, p1, p2, k3: a lens a real stereo head might have, not a fisheye.
        if (const auto v = r.numbers(key, 5, 5, NumberRange::closed(-2.0, 2.0)))
            std::copy(v->begin(), v->end(), out.begin());
    };
    readDistortion("distortion_left", cam.distortionLeft);
    readDistortion("distortion_right", cam.distortionRight);
    cam.matchedDepth = r.choice("depth", {"ray-cast", "matched"}, 0) == 1;
    if (const json* matcher = r.child("matcher");
        matcher && JsonReader::expectObject(*matcher, "camera.matcher", r.errors())) {
        JsonReader m(*matcher, "camera.matcher", r.errors());
        stereo::readMatcherSettings(m, cam.matcher);
        m.rejectUnknownKeys();
        if (!cam.matchedDepth) r.errors().add("camera.matcher", "only with \"depth\": \"matched\"");
    }
    if (cam.matchedDepth && !cam.renderRight)
        r.errors().add("camera.render_right", "must be true with \"depth\": \"matched\"");
    if (cam.matchedDepth && (cam.hasDistortion() || !cam.rightOffset.isApprox(Pose::Identity())))
        r.errors().add("camera.depth",
                       "out of range: \"matched\" needs a rectified pair in this version: "
                       "leave out distortion_left, distortion_right and right_offset");
    r.rejectUnknownKeys();
}

void readRobot(JsonReader& top, Scene& scene) {
    RobotModel& robot = scene.robot;
    // Without an initial pose: 700 mm above the table centre, looking straight down, image up
    // pointing away from the robot base.
    robot.initialToolInBase =
        poseFromXyzRpy(scene.tableCenterMm.x(), scene.tableCenterMm.y(),
                       scene.tableHeightMm + 700.0, std::numbers::pi, 0.0, -std::numbers::pi / 2);
    const json* node = top.child("robot");
    if (!node || !JsonReader::expectObject(*node, "robot", top.errors())) return;
    JsonReader r(*node, "robot", top.errors());
    if (const json* tool = r.child("initial_tool");
        tool && JsonReader::expectObject(*tool, "robot.initial_tool", r.errors())) {
        JsonReader t(*tool, "robot.initial_tool", r.errors());
        const Eigen::Vector3d p = t.vector3("position_mm", robot.initialToolInBase.translation(),
                                            NumberRange::any(), true);
        const Eigen::Vector3d rpy = t.vector3("rpy_deg", Eigen::Vector3d(180.0, 0.0, -90.0),
                                              NumberRange::closed(-360.0, 360.0));
        robot.initialToolInBase =
            poseFromXyzRpy(p.x(), p.y(), p.z(), rpy[0] * kDeg, rpy[1] * kDeg, rpy[2] * kDeg);
        t.rejectUnknownKeys();
    }
    robot.workspaceMinMm = r.vector3("workspace_min_mm", robot.workspaceMinMm, NumberRange::any());
    robot.workspaceMaxMm = r.vector3("workspace_max_mm", robot.workspaceMaxMm, NumberRange::any());
    robot.maxLinearSpeedMmS =
        r.number("max_linear_speed_mm_s", robot.maxLinearSpeedMmS, {0.0, 10000.0, true, false});
    robot.maxLinearAccelMmS2 =
        r.number("max_linear_accel_mm_s2", robot.maxLinearAccelMmS2, {0.0, 100000.0, true, false});
    robot.maxAngularSpeedRadS =
        r.number("max_angular_speed_deg_s", robot.maxAngularSpeedRadS / kDeg,
                 {0.0, 2000.0, true, false}) *
        kDeg;
    robot.maxAngularAccelRadS2 =
        r.number("max_angular_accel_deg_s2", robot.maxAngularAccelRadS2 / kDeg,
                 {0.0, 50000.0, true, false}) *
        kDeg;
    robot.latencyS = r.number("latency_s", robot.latencyS, NumberRange::closed(0.0, 1.0));
    r.rejectUnknownKeys();

    for (int i = 0; i < 3; ++i) {
        if (robot.workspaceMinMm[i] >= robot.workspaceMaxMm[i]) {
            r.errors().add(indexed("robot.workspace_max_mm", static_cast<std::size_t>(i)),
                           "out of range: must be greater than robot.workspace_min_mm[" +
                               std::to_string(i) + "]");
        }
    }
    const Eigen::Vector3d p = robot.initialToolInBase.translation();
    if ((p.array() < robot.workspaceMinMm.array()).any() ||
        (p.array() > robot.workspaceMaxMm.array()).any()) {
        r.errors().add("robot.initial_tool.position_mm",
                       "out of range: the initial tool position lies outside the workspace box");
    }
}

void readMotion(JsonReader& obj, const std::string& objPath, SceneObject& o, double restTopZ,
                bool& positionFromMotion) {
    positionFromMotion = false;
    const json* node = obj.child("motion");
    if (!node) return;
    const std::string path = objPath + ".motion";
    if (!JsonReader::expectObject(*node, path, obj.errors())) return;
    JsonReader r(*node, path, obj.errors());
    Motion& m = o.motion;
    const int kind =
        r.choice("kind", {"static", "turntable", "linear_actuator", "scripted_path"}, 0, true);
    m.kind = static_cast<MotionKind>(kind);
    switch (m.kind) {
        case MotionKind::Static:
            break;
        case MotionKind::Turntable: {
            const Eigen::Vector2d c =
                r.vector2("center_mm", Eigen::Vector2d::Zero(), NumberRange::any(), true);
            m.centerMm = Eigen::Vector3d(c.x(), c.y(), restTopZ);
            m.radiusMm = r.number("radius_mm", 0.0, NumberRange::closed(0.0, 5000.0), true);
            m.periodS = r.number("period_s", 4.0, {0.0, 3600.0, true, false}, true);
            m.phaseRad = r.number("phase_deg", 0.0, NumberRange::closed(-360.0, 360.0)) * kDeg;
            m.clockwise = r.boolean("clockwise", false);
            positionFromMotion = true;
            break;
        }
        case MotionKind::LinearActuator:
            m.strokeMm = r.number("stroke_mm", 0.0, {0.0, 5000.0, true, false}, true);
            m.periodS = r.number("period_s", 3.0, {0.0, 3600.0, true, false}, true);
            m.directionRad =
                r.number("direction_deg", 0.0, NumberRange::closed(-360.0, 360.0)) * kDeg;
            m.inclineRad = r.number("incline_deg", 0.0, NumberRange::closed(-89.0, 89.0)) * kDeg;
            m.phaseRad = r.number("phase_deg", 0.0, NumberRange::closed(-360.0, 360.0)) * kDeg;
            break;
        case MotionKind::ScriptedPath: {
            m.speedMmS = r.number("speed_mm_s", 100.0, {0.0, 5000.0, true, false});
            m.alignWithPath = r.boolean("align_with_path", false);
            positionFromMotion = true;
            const json* wp = r.child("waypoints_mm");
            const std::string wpPath = path + ".waypoints_mm";
            if (!wp) {
                r.errors().add(wpPath, "missing required field");
                break;
            }
            if (!wp->is_array()) {
                r.errors().add(wpPath,
                               "wrong type: expected an array of [x, y] or "
                               "[x, y, mount_height] points, got " +
                                   jsonTypeName(*wp));
                break;
            }
            if (wp->size() < 2) {
                r.errors().add(wpPath, "out of range: a path needs at least 2 waypoints, got " +
                                           std::to_string(wp->size()));
                break;
            }
            for (std::size_t i = 0; i < wp->size(); ++i) {
                const json& p = (*wp)[i];
                const std::string pPath = indexed(wpPath, i);
                if (!p.is_array() || p.size() < 2 || p.size() > 3) {
                    r.errors().add(pPath,
                                   "wrong type: expected [x, y] or [x, y, mount_height] "
                                   "in mm, got " +
                                       jsonTypeName(p) +
                                       (p.is_array() ? " of length " + std::to_string(p.size())
                                                     : std::string()));
                    continue;
                }
                Eigen::Vector3d q(0.0, 0.0, restTopZ);
                bool ok = true;
                for (std::size_t k = 0; k < p.size(); ++k) {
                    if (!p[k].is_number() || !std::isfinite(p[k].get<double>())) {
                        r.errors().add(indexed(pPath, k),
                                       "wrong type: expected a number, got " + jsonTypeName(p[k]));
                        ok = false;
                        continue;
                    }
                    const double v = p[k].get<double>();
                    if (k < 2)
                        q[static_cast<Eigen::Index>(k)] = v;
                    else
                        q.z() = restTopZ - o.mountHeightMm + v;  // its own mount height
                }
                if (ok) m.waypointsMm.push_back(q);
            }
            for (std::size_t i = 1; i < m.waypointsMm.size(); ++i) {
                if ((m.waypointsMm[i] - m.waypointsMm[i - 1]).norm() < 1e-6) {
                    r.errors().add(indexed(wpPath, i),
                                   "out of range: repeats the previous waypoint");
                }
            }
            break;
        }
    }
    r.rejectUnknownKeys();
}

void readObject(const json& node, const std::string& path, Scene& scene, JsonProblems& errors) {
    if (!JsonReader::expectObject(node, path, errors)) return;
    JsonReader r(node, path, errors);
    SceneObject o;
    o.name = r.string("name", "", true);
    if (r.has("name") && o.name.empty()) errors.add(path + ".name", "out of range: empty name");
    constexpr std::array kShapes{ObjectShape::Plate, ObjectShape::Car, ObjectShape::Disc};
    o.shape = kShapes[static_cast<std::size_t>(r.choice("shape", {"plate", "car", "disc"}, 0))];
    const int surface = r.choice("surface", {"printed", "plain", "chessboard"}, 0);
    o.surface =
        surface == 1 ? Surface::Plain : (surface == 2 ? Surface::Chessboard : Surface::Printed);
    if (const json* board = r.child("board");
        board && JsonReader::expectObject(*board, path + ".board", errors)) {
        JsonReader b(*board, path + ".board", errors);
        if (const auto corners = b.numbers("inner_corners", 2, 2, NumberRange::closed(2.0, 50.0))) {
            o.board.cols = static_cast<int>((*corners)[0]);
            o.board.rows = static_cast<int>((*corners)[1]);
            if (o.board.cols != (*corners)[0] || o.board.rows != (*corners)[1])
                errors.add(path + ".board.inner_corners", "out of range: whole numbers expected");
        }
        o.board.squareMm = b.number("square_mm", o.board.squareMm, NumberRange::closed(1.0, 500.0));
        b.rejectUnknownKeys();
        if (o.surface != Surface::Chessboard)
            errors.add(path + ".board", "only for surface \"chessboard\"");
    }
    const Eigen::Vector3d defaultSize = o.shape == ObjectShape::Car
                                            ? Eigen::Vector3d(400.0, 180.0, 120.0)
                                            : Eigen::Vector3d(110.0, 110.0, 2.0);
    o.sizeMm = r.vector3("size_mm", defaultSize, {0.0, 5000.0, true, false});
    // A disc's outline is its diameter both ways: a length and a different width would be an
    // ellipse, which the renderer does not draw.
    if (o.shape == ObjectShape::Disc && o.sizeMm.x() != o.sizeMm.y())
        errors.add(path + ".size_mm", "out of range: a disc is [diameter, diameter, thickness]");
    if (o.surface == Surface::Chessboard) {
        // The print (inner corners plus one square each side) must fit on the top face.
        const double needX = (o.board.cols + 1) * o.board.squareMm;
        const double needY = (o.board.rows + 1) * o.board.squareMm;
        if (o.shape != ObjectShape::Plate)
            errors.add(path + ".surface", "a chessboard is printed on a plate only");
        else if (o.sizeMm.x() < needX || o.sizeMm.y() < needY)
            errors.add(path + ".size_mm", "out of range: the chessboard needs at least " +
                                              std::to_string(needX) + " x " +
                                              std::to_string(needY) + " mm of top face");
    }
    o.mountHeightMm = r.number("mount_height_mm", 0.0, NumberRange::closed(0.0, 2000.0));
    o.patternSeed = r.integer("pattern_seed", 1, NumberRange::closed(0, 1e9));
    o.patternBlockMm = r.number("pattern_block_mm", 3.0, NumberRange::closed(0.5, 50.0));
    const double yaw = r.number("yaw_deg", 0.0, NumberRange::closed(-360.0, 360.0)) * kDeg;
    const double roll = r.number("roll_deg", 0.0, NumberRange::closed(-80.0, 80.0)) * kDeg;
    const double pitch = r.number("pitch_deg", 0.0, NumberRange::closed(-80.0, 80.0)) * kDeg;

    // A plate's (disc's) pose is its top face centre; a car's is the centre of its footprint.
    const double baseZ = scene.tableHeightMm + o.mountHeightMm;
    const double restZ = o.shape == ObjectShape::Car ? baseZ : baseZ + o.sizeMm.z();
    bool positionFromMotion = false;
    readMotion(r, path, o, restZ, positionFromMotion);

    Eigen::Vector3d position(0.0, 0.0, restZ);
    const std::string positionPath = path + ".position_mm";
    if (positionFromMotion) {
        if (r.has("position_mm")) {
            r.child("position_mm");
            errors.add(positionPath,
                       "not allowed with this motion kind: the position follows "
                       "from the motion (turntable centre, radius and phase, or "
                       "the first waypoint)");
        }
        if (o.motion.kind == MotionKind::Turntable) {
            position.head<2>() = o.motion.centerMm.head<2>() +
                                 o.motion.radiusMm * Eigen::Vector2d(std::cos(o.motion.phaseRad),
                                                                     std::sin(o.motion.phaseRad));
        } else if (!o.motion.waypointsMm.empty()) {
            position = o.motion.waypointsMm.front();
        }
    } else {
        const Eigen::Vector2d xy =
            r.vector2("position_mm", Eigen::Vector2d::Zero(), NumberRange::any(), true);
        position.head<2>() = xy;
    }
    o.pose = poseFromXyzRpy(position.x(), position.y(), position.z(), roll, pitch, yaw);
    r.rejectUnknownKeys();
    scene.objects.push_back(std::move(o));
}

void readObjects(JsonReader& top, Scene& scene) {
    const json* node = top.child("objects");
    if (!node) {
        top.errors().add("objects", "missing required field");
        return;
    }
    if (!node->is_array()) {
        top.errors().add("objects", "wrong type: expected an array, got " + jsonTypeName(*node));
        return;
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < node->size(); ++i) {
        const std::string path = indexed("objects", i);
        const std::size_t before = scene.objects.size();
        readObject((*node)[i], path, scene, top.errors());
        if (scene.objects.size() == before) continue;
        const std::string& name = scene.objects.back().name;
        if (!name.empty() && !names.insert(name).second) {
            top.errors().add(path + ".name", "duplicate name '" + name + "'");
        }
    }
}

void readDefaults(JsonReader& top, Scene& scene) {
    const json* node = top.child("defaults");
    if (!node || !JsonReader::expectObject(*node, "defaults", top.errors())) return;
    JsonReader r(*node, "defaults", top.errors());
    SceneDefaults& d = scene.defaults;
    auto objectName = [&](const char* key) {
        const std::string name = r.string(key, "");
        if (name.empty()) return name;
        for (const auto& o : scene.objects) {
            if (o.name == name) return name;
        }
        r.errors().add(r.childPath(key), "unknown object '" + name +
                                             "' (no entry in objects "
                                             "has this name)");
        return std::string();
    };
    d.trackTarget = objectName("track_target");
    d.stepTarget = objectName("step_target");
    const bool hasStart = r.has("contour_start_mm");
    const bool hasEnd = r.has("contour_end_mm");
    d.contourStartMm = r.vector3("contour_start_mm", Eigen::Vector3d::Zero(), NumberRange::any());
    d.contourEndMm = r.vector3("contour_end_mm", Eigen::Vector3d::Zero(), NumberRange::any());
    if (hasStart != hasEnd) {
        r.errors().add(hasStart ? "defaults.contour_end_mm" : "defaults.contour_start_mm",
                       "missing required field (contour start and end come together)");
    }
    d.hasContour = hasStart && hasEnd;
    r.rejectUnknownKeys();
}

}  // namespace

Pose chessboardInObject(const ChessboardPrint& board) {
    Pose p = Pose::Identity();
    p.translation() = Eigen::Vector3d(-0.5 * (board.cols - 1) * board.squareMm,
                                      -0.5 * (board.rows - 1) * board.squareMm, 0.0);
    return p;
}

Pose CameraModel::rightInLeft() const {
    return Pose(Eigen::Translation3d(baselineMm, 0.0, 0.0)) * rightOffset;
}

bool CameraModel::hasDistortion() const {
    for (int i = 0; i < 5; ++i)
        if (distortionLeft[static_cast<std::size_t>(i)] != 0.0 ||
            distortionRight[static_cast<std::size_t>(i)] != 0.0)
            return true;
    return false;
}

Result<Scene> parseScene(const std::string& jsonText, const std::string& sourceName) {
    auto parsed = parseJsonText(jsonText, sourceName);
    if (!parsed) return Result<Scene>::failure(parsed.error());
    const json& root = parsed.value();
    JsonProblems errors(sourceName);
    if (!JsonReader::expectObject(root, "", errors)) {
        return Result<Scene>::failure(errors.joined());
    }
    Scene scene;
    scene.source = sourceName;
    JsonReader top(root, "", errors);
    scene.name = top.string("name", "", true);
    scene.description = top.string("description", "");
    readTable(top, scene);
    readCamera(top, scene.camera);
    readRobot(top, scene);
    readObjects(top, scene);
    readDefaults(top, scene);
    top.rejectUnknownKeys();
    if (!errors.empty()) return Result<Scene>::failure(errors.joined());
    return scene;
}

Result<Scene> loadSceneFile(const std::string& path) {
    auto text = readTextFile(path, "scene file");
    if (!text) return Result<Scene>::failure(text.error());
    return parseScene(text.value(), path);
}

std::vector<std::string> builtinSceneNames() {
    std::vector<std::string> names;
    for (const auto& entry : builtinSceneTexts()) names.emplace_back(entry.name);
    return names;
}

namespace {
std::string builtinList() {
    std::string list;
    for (const auto& n : builtinSceneNames()) list += (list.empty() ? "" : ", ") + n;
    return list;
}
}  // namespace

Result<Scene> loadBuiltinScene(const std::string& name) {
    for (const auto& entry : builtinSceneTexts()) {
        if (name == entry.name) return parseScene(entry.json, "built-in:" + name);
    }
    return Result<Scene>::failure("unknown built-in scene '" + name +
                                  "' (built-in scenes: " + builtinList() + ")");
}

Result<Scene> loadScene(const std::string& nameOrFile) {
    for (const auto& entry : builtinSceneTexts()) {
        if (nameOrFile == entry.name) return loadBuiltinScene(nameOrFile);
    }
    std::error_code ec;
    if (!std::filesystem::exists(nameOrFile, ec)) {
        return Result<Scene>::failure("scene '" + nameOrFile + "': neither a built-in scene (" +
                                      builtinList() + ") nor an existing file");
    }
    return loadSceneFile(nameOrFile);
}

}  // namespace vgr::sim
