#include "app/CellFile.h"

#include "app/BuiltinCells.h"
#include "core/calibration/HandEyeCalibrationFile.h"
#include "core/calibration/StereoCalibrationFile.h"
#include "core/common/JsonReader.h"
#include "core/control/GainProfileJson.h"
#include "core/control/SafetyLimitsJson.h"
#include "core/perception/PerceptionConfigJson.h"
#include "core/stereo/StereoMatcherSettingsJson.h"
#include "drivers/sim/Scene.h"
#include "drivers/stereo/StereoCameraSettings.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <numbers>

namespace vgr::app {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string schemeOf(const std::string& uri) { return uri.substr(0, uri.find(':')); }
std::string restOf(const std::string& uri) {
    const auto colon = uri.find(':');
    return colon == std::string::npos ? std::string() : uri.substr(colon + 1);
}

bool isBuiltinScene(const std::string& name) {
    const auto names = sim::builtinSceneNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

bool isBuiltinGainProfile(const std::string& name) {
    const auto names = builtinGainProfileNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

// Paths in a cell file are relative to its folder.
std::string resolved(const std::string& path, const std::string& baseDir) {
    if (path.empty() || baseDir.empty() || fs::path(path).is_absolute()) return path;
    return (fs::path(baseDir) / path).lexically_normal().string();
}

std::optional<PoseInFlange> readPose(JsonReader& r, const char* key) {
    const json* node = r.child(key);
    if (!node || !JsonReader::expectObject(*node, r.childPath(key), r.errors()))
        return std::nullopt;
    JsonReader p(*node, r.childPath(key), r.errors());
    PoseInFlange pose;
    pose.positionMm = p.vector3("position_mm", pose.positionMm, NumberRange::closed(-2000, 2000));
    pose.rpyDeg = p.vector3("rpy_deg", pose.rpyDeg, NumberRange::closed(-360, 360));
    p.rejectUnknownKeys();
    return pose;
}

// A driver's "settings" block that this driver does not take: empty or refused key by key.
void refuseSettings(JsonReader& r, const std::string& why) {
    const json* node = r.child("settings");
    if (!node || !JsonReader::expectObject(*node, r.childPath("settings"), r.errors())) return;
    for (auto it = node->begin(); it != node->end(); ++it)
        r.errors().add(r.childPath("settings") + "." + it.key(), "unknown key (" + why + ")");
}

// Returns the URI as written (a scene file's path may differ from the resolved one).
std::string readCamera(JsonReader& top, const std::string& baseDir, CellFile& cell) {
    const json* node = top.child("camera");
    if (!node) {
        top.errors().add("camera", "missing required field");
        return {};
    }
    if (!JsonReader::expectObject(*node, "camera", top.errors())) return {};
    JsonReader r(*node, "camera", top.errors());
    const std::string uri = r.string("uri", "", true);
    const std::string scheme = schemeOf(uri), rest = restOf(uri);
    if (!r.has("uri")) {
    } else if (scheme == "sim") {
        if (rest.empty())
            r.errors().add("camera.uri", "out of range: give the scene, sim:SCENE");
        else if (isBuiltinScene(rest))
            cell.cameraUri = uri;
        else if (const std::string file = resolved(rest, baseDir); fs::is_regular_file(file))
            cell.cameraUri = "sim:" + file;
        else
            r.errors().add("camera.uri", "out of range: '" + rest +
                                             "' is neither a built-in scene nor a scene file");
        refuseSettings(r, "the simulated camera takes no settings: its scene describes it");
    } else if (scheme == "playback") {
        const std::string dir = resolved(rest, baseDir);
        if (rest.empty() || !fs::is_directory(dir))
            r.errors().add("camera.uri",
                           "out of range: '" + rest + "' is not a recording folder (playback:DIR)");
        else
            cell.cameraUri = "playback:" + dir;
        refuseSettings(r, "a playback takes no settings: its session.json describes the camera");
    } else if (scheme == "stereo") {
        auto settings = stereo::parseStereoUri(rest);
        if (!settings) {
            r.errors().add("camera.uri", "out of range: " + settings.error());
        } else {
            stereo::StereoCameraSettings& s = settings.value();
            // Files and a calibration named in the URI are relative to the cell file too.
            if (s.kind == stereo::StereoSourceKind::Files) {
                s.left = resolved(s.left, baseDir);
                s.right = resolved(s.right, baseDir);
            }
            s.calibrationFile = resolved(s.calibrationFile, baseDir);
            if (const json* node = r.child("settings");
                node && JsonReader::expectObject(*node, "camera.settings", r.errors())) {
                JsonReader settingsReader(*node, "camera.settings", r.errors());
                stereo::readStereoCameraSettings(settingsReader, s);
                settingsReader.rejectUnknownKeys();
            }
            cell.cameraUri = uri;
            cell.stereoCamera = s;
        }
    } else if (scheme == "egm") {
        r.errors().add("camera.uri", "out of range: egm is a robot driver; put it under robot.uri");
    } else {
        r.errors().add("camera.uri", "unknown value '" + uri +
                                         "' (expected sim:SCENE, playback:DIR or stereo:SOURCE)");
    }
    r.rejectUnknownKeys();
    return uri;
}

void readEgmSettings(JsonReader& r, egm::EgmSettings& s) {
    const json* node = r.child("settings");
    if (!node || !JsonReader::expectObject(*node, r.childPath("settings"), r.errors())) return;
    JsonReader e(*node, r.childPath("settings"), r.errors());
    const NumberRange timeout{0.0, 10.0, true, false};
    s.bindHost = e.string("bindHost", s.bindHost);
    s.linkTimeoutS = e.number("linkTimeoutS", s.linkTimeoutS, timeout);
    s.commandTimeoutS = e.number("commandTimeoutS", s.commandTimeoutS, timeout);
    s.maxDeviationMm = e.number("maxDeviationMm", s.maxDeviationMm, NumberRange::positive());
    s.maxDeviationRad = e.number("maxDeviationRad", s.maxDeviationRad, NumberRange::positive());
    s.maxSpeedMmS = e.number("maxSpeedMmS", s.maxSpeedMmS, NumberRange::positive());
    s.maxAngularSpeedRadS =
        e.number("maxAngularSpeedRadS", s.maxAngularSpeedRadS, NumberRange::positive());
    e.rejectUnknownKeys();
}

void readRobot(JsonReader& top, const std::string& writtenCameraUri, CellFile& cell) {
    const json* node = top.child("robot");
    if (!node) {
        // A camera alone (a playback, a stereo camera to watch through) needs no robot.
        if (schemeOf(writtenCameraUri) != "playback" && schemeOf(writtenCameraUri) != "stereo")
            top.errors().add("robot", "missing required field");
        return;
    }
    if (!JsonReader::expectObject(*node, "robot", top.errors())) return;
    JsonReader r(*node, "robot", top.errors());
    const std::string uri = r.string("uri", "", true);
    if (r.child("latency_s"))  // known here even when absent
        cell.robotLatencyS = r.number("latency_s", 0.03, NumberRange::closed(0.0, 1.0));
    const std::string scheme = schemeOf(uri);
    if (!r.has("uri")) {
    } else if (scheme == "sim") {
        // One simulated cell: its arm and its camera share the scene.
        if (schemeOf(writtenCameraUri) != "sim")
            r.errors().add("robot.uri",
                           "out of range: the simulated arm comes with the "
                           "simulated camera (camera.uri sim:SCENE)");
        else if (uri != writtenCameraUri)
            r.errors().add("robot.uri", "out of range: '" + uri + "' is not the camera's scene (" +
                                            writtenCameraUri + ")");
        else
            cell.robotUri = cell.cameraUri;
        refuseSettings(r, "the simulated arm takes no settings: its scene describes it");
    } else if (scheme == "egm") {
        auto settings = egm::egmSettingsFromAddress(restOf(uri));
        if (!settings) {
            r.errors().add("robot.uri", "out of range: " + settings.error());
        } else {
            readEgmSettings(r, settings.value());
            if (Status v = egm::validate(settings.value()); !v)
                r.errors().add("robot.settings", "out of range: " + v.message());
            cell.robotUri = uri;
            cell.egm = settings.value();
        }
        if (schemeOf(cell.cameraUri) == "playback")
            r.errors().add("robot.uri",
                           "out of range: a playback cannot ride on an egm robot; give a "
                           "simulated (sim:SCENE) or stereo camera (stereo:SOURCE)");
    } else {
        r.errors().add("robot.uri",
                       "unknown value '" + uri + "' (expected sim:SCENE or egm:HOST:PORT)");
    }
    r.rejectUnknownKeys();
}

void readMountAndTool(JsonReader& top, const std::string& baseDir, CellFile& cell) {
    if (const json* mount = top.child("mount")) {
        if (mount->is_string()) {
            cell.mountFile = resolved(mount->get<std::string>(), baseDir);
            auto pose = calib::readCameraMount(cell.mountFile);
            if (pose)
                cell.mountFromFile = pose.value();
            else
                top.errors().add("mount", "cannot read the hand-eye calibration: " + pose.error());
        } else if (mount->is_object()) {
            cell.mountInline = readPose(top, "mount");
        } else {
            top.errors().add("mount",
                             "wrong type: expected a hand-eye calibration file name or an "
                             "object with position_mm and rpy_deg, got " +
                                 jsonTypeName(*mount));
        }
    }
    if (const json* tool = top.child("tool");
        tool && JsonReader::expectObject(*tool, "tool", top.errors())) {
        JsonReader t(*tool, "tool", top.errors());
        cell.toolName = t.string("name", "");
        PoseInFlange pose;
        pose.positionMm =
            t.vector3("position_mm", pose.positionMm, NumberRange::closed(-2000, 2000));
        pose.rpyDeg = t.vector3("rpy_deg", pose.rpyDeg, NumberRange::closed(-360, 360));
        t.rejectUnknownKeys();
        cell.tool = pose;
        if (!cell.mountFromFile && !cell.mountInline && !top.has("mount"))
            top.errors().add("tool",
                             "needs the camera mount (mount): without it the robot is "
                             "commanded in the camera frame");
        if (schemeOf(cell.robotUri) == "sim")
            top.errors().add("tool",
                             "out of range: the simulated arm is commanded in its "
                             "flange; leave tool out");
    }
}

void readSettings(JsonReader& top, const std::string& baseDir, CellFile& cell) {
    if (const json* node = top.child("limits");
        node && JsonReader::expectObject(*node, "limits", top.errors())) {
        JsonReader r(*node, "limits", top.errors());
        SafetyLimits l;
        readMotionLimits(r, l);
        r.rejectUnknownKeys();
        cell.motionLimits = l;
    }
    if (const json* node = top.child("watchdog");
        node && JsonReader::expectObject(*node, "watchdog", top.errors())) {
        JsonReader r(*node, "watchdog", top.errors());
        SafetyLimits l;
        readWatchdogTimes(r, l);
        r.rejectUnknownKeys();
        cell.watchdog = l;
    }
    if (const json* node = top.child("gains")) {
        if (node->is_string()) {
            const std::string name = node->get<std::string>();
            cell.gainsProfile = isBuiltinGainProfile(name) ? name : resolved(name, baseDir);
            if (auto g = loadGainProfile(cell.gainsProfile); !g)
                top.errors().add("gains", "cannot use the gain profile: " + g.error());
        } else if (node->is_object()) {
            cell.gains = readGainProfile(*node, "gains", top.errors());
        } else {
            top.errors().add("gains",
                             "wrong type: expected a profile name, a profile file or "
                             "an inline profile object, got " +
                                 jsonTypeName(*node));
        }
    }
    if (const json* node = top.child("perception");
        node && JsonReader::expectObject(*node, "perception", top.errors())) {
        JsonReader r(*node, "perception", top.errors());
        PerceptionConfig p;
        readPerceptionConfig(r, p);
        r.rejectUnknownKeys();
        if (Status v = p.validate(); !v && top.errors().empty())
            top.errors().add("perception", "out of range: " + v.message());
        cell.perception = p;
    }
    if (const json* node = top.child("stereo_matcher");
        node && JsonReader::expectObject(*node, "stereo_matcher", top.errors())) {
        JsonReader r(*node, "stereo_matcher", top.errors());
        stereo::StereoMatcherSettings m;
        stereo::readMatcherSettings(r, m);
        r.rejectUnknownKeys();
        cell.stereoMatcher = m;
    }
    cell.calibrationFile = resolved(top.string("calibration", ""), baseDir);
    if (!cell.calibrationFile.empty())
        if (auto c = calib::readStereoCalibration(cell.calibrationFile); !c)
            top.errors().add("calibration", "cannot read the stereo calibration: " + c.error());
}

json poseJson(const PoseInFlange& p) {
    return {{"position_mm", {p.positionMm.x(), p.positionMm.y(), p.positionMm.z()}},
            {"rpy_deg", {p.rpyDeg.x(), p.rpyDeg.y(), p.rpyDeg.z()}}};
}

json egmSettingsJson(const egm::EgmSettings& s) {
    json out{{"linkTimeoutS", s.linkTimeoutS},     {"commandTimeoutS", s.commandTimeoutS},
             {"maxDeviationMm", s.maxDeviationMm}, {"maxDeviationRad", s.maxDeviationRad},
             {"maxSpeedMmS", s.maxSpeedMmS},       {"maxAngularSpeedRadS", s.maxAngularSpeedRadS}};
    if (!s.bindHost.empty()) out["bindHost"] = s.bindHost;
    return out;
}

}  // namespace

Pose PoseInFlange::pose() const {
    return poseFromXyzRpy(positionMm.x(), positionMm.y(), positionMm.z(), rpyDeg.x() * kDeg,
                          rpyDeg.y() * kDeg, rpyDeg.z() * kDeg);
}

std::string CellFile::simulatedScene() const {
    return schemeOf(cameraUri) == "sim" ? restOf(cameraUri) : std::string();
}

std::optional<Pose> CellFile::cameraInTool() const {
    std::optional<Pose> mount = mountFromFile;
    if (mountInline) mount = mountInline->pose();
    if (!mount) return std::nullopt;
    return tool ? Pose(tool->pose().inverse() * *mount) : *mount;
}

Result<CellFile> parseCellFile(const std::string& jsonText, const std::string& sourceName,
                               const std::string& baseDir) {
    auto doc = parseJsonText(jsonText, sourceName);
    if (!doc) return Result<CellFile>::failure(doc.error());
    JsonProblems problems(sourceName);
    if (!JsonReader::expectObject(doc.value(), "", problems))
        return Result<CellFile>::failure(problems.joined());
    CellFile cell;
    cell.source = sourceName;
    JsonReader top(doc.value(), "", problems);
    cell.name = top.string("name", "", true);
    cell.description = top.string("description", "");
    const std::string writtenCameraUri = readCamera(top, baseDir, cell);
    readRobot(top, writtenCameraUri, cell);
    readMountAndTool(top, baseDir, cell);
    readSettings(top, baseDir, cell);
    top.rejectUnknownKeys();
    if (!problems.empty()) return Result<CellFile>::failure(problems.joined());
    return cell;
}

Result<CellFile> loadCellFile(const std::string& path) {
    auto text = readTextFile(path, "cell file");
    if (!text) return Result<CellFile>::failure(text.error());
    const fs::path dir = fs::absolute(fs::path(path)).parent_path();
    return parseCellFile(text.value(), path, dir.string());
}

std::vector<std::string> builtinCellNames() {
    std::vector<std::string> names;
    for (const auto& entry : builtinCellTexts()) names.emplace_back(entry.name);
    return names;
}

Result<CellFile> loadCell(const std::string& nameOrFile) {
    for (const auto& entry : builtinCellTexts())
        if (nameOrFile == entry.name)
            return parseCellFile(entry.json, "built-in:" + nameOrFile, "");
    return loadCellFile(nameOrFile);
}

std::string cellFileToJson(const CellFile& cell) {
    json doc = json::object();
    doc["name"] = cell.name;
    if (!cell.description.empty()) doc["description"] = cell.description;
    doc["camera"] = {{"uri", cell.cameraUri}};
    if (cell.stereoCamera)
        doc["camera"]["settings"] = stereo::stereoCameraSettingsJson(*cell.stereoCamera);
    if (!cell.robotUri.empty()) {
        json robot{{"uri", cell.robotUri}};
        if (cell.robotLatencyS) robot["latency_s"] = *cell.robotLatencyS;
        if (cell.egm) robot["settings"] = egmSettingsJson(*cell.egm);
        doc["robot"] = robot;
    }
    if (!cell.mountFile.empty())
        doc["mount"] = cell.mountFile;
    else if (cell.mountInline)
        doc["mount"] = poseJson(*cell.mountInline);
    if (cell.tool) {
        json tool = poseJson(*cell.tool);
        if (!cell.toolName.empty()) tool["name"] = cell.toolName;
        doc["tool"] = tool;
    }
    if (cell.motionLimits) doc["limits"] = motionLimitsJson(*cell.motionLimits);
    if (cell.watchdog) doc["watchdog"] = watchdogTimesJson(*cell.watchdog);
    if (cell.gains)
        doc["gains"] = gainProfileJson(*cell.gains);
    else if (!cell.gainsProfile.empty())
        doc["gains"] = cell.gainsProfile;
    if (cell.perception) doc["perception"] = perceptionConfigJson(*cell.perception);
    if (cell.stereoMatcher)
        doc["stereo_matcher"] = stereo::matcherSettingsJson(*cell.stereoMatcher);
    if (!cell.calibrationFile.empty()) doc["calibration"] = cell.calibrationFile;
    return doc.dump(2) + "\n";
}

CellFile cellFromDriverUri(const std::string& uri) {
    CellFile cell;
    cell.source = uri;
    const std::string rest = restOf(uri);
    cell.name = rest.empty() ? uri : fs::path(rest).stem().string();
    cell.cameraUri = uri == "sim" ? std::string("sim:paper-tracking") : uri;
    if (schemeOf(cell.cameraUri) == "sim") cell.robotUri = cell.cameraUri;
    return cell;
}

}  // namespace vgr::app
