#pragma once
// A cell described by a JSON file (schema: resources/cells/README.md): which camera and robot
// drivers, with their settings, the camera mount and the tool the robot is commanded in, the
// limits and watchdog ages, the gains, the perception settings and the calibration file. It is
// read as strictly as a scene: every problem is reported as `FILE: PATH: problem` and unknown
// keys are refused. Paths in the file are relative to the file's folder; they are kept
// absolute once read, so a cell saved elsewhere still finds them.

#include "core/common/Status.h"
#include "core/control/PidGains.h"
#include "core/control/SafetyLimits.h"
#include "core/geometry/Pose.h"
#include "core/perception/PerceptionConfig.h"
#include "core/stereo/StereoMatcherSettings.h"
#include "drivers/egm/EgmSettings.h"
#include "drivers/stereo/StereoCameraSettings.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace vgr::app {

// A pose as a cell file gives it: position in mm and roll, pitch, yaw in degrees (applied as
// poseFromXyzRpy does). Kept as written, so that a saved file reads back to the same numbers.
struct PoseInFlange {
    Eigen::Vector3d positionMm = Eigen::Vector3d::Zero();
    Eigen::Vector3d rpyDeg = Eigen::Vector3d::Zero();
    Pose pose() const;
};

struct CellFile {
    std::string source;  // the file, or "built-in:NAME", for messages
    std::string name;
    std::string description;

    std::string cameraUri;  // sim:SCENE, playback:DIR or stereo:SOURCE
    // A stereo camera's source and settings (the URI's options, then the file's settings).
    std::optional<stereo::StereoCameraSettings> stereoCamera;
    std::string robotUri;  // sim:SCENE (the camera's scene) or egm:HOST:PORT; empty: none
    std::optional<egm::EgmSettings> egm;  // with an egm robot: its settings (address from the URI)
    std::optional<double> robotLatencyS;  // command to motion; absent: what the driver reports

    // The left camera in the flange: from a hand-eye calibration file or given inline. Absent:
    // the robot is commanded in the camera frame (its tool is the camera's optical centre).
    std::string mountFile;              // a hand-eye calibration YAML (camera_in_flange)...
    std::optional<Pose> mountFromFile;  // ...and the mount read from it
    std::optional<PoseInFlange> mountInline;
    // The TCP the robot is commanded in, in the flange; absent: the flange itself.
    std::string toolName;
    std::optional<PoseInFlange> tool;

    // Absent: the limits the robot driver reports, a tenth inside them.
    std::optional<SafetyLimits> motionLimits;
    // Absent: the watchdog and target-loss defaults (SafetyLimits).
    std::optional<SafetyLimits> watchdog;
    // A profile name or file, or a profile given inline; neither: "default".
    std::string gainsProfile;
    std::optional<GainProfile> gains;
    std::optional<PerceptionConfig> perception;
    // The stereo camera's matcher; absent: the defaults (StereoMatcherSettings). Used by a
    // stereo: camera and by a simulated camera whose scene matches its images.
    std::optional<stereo::StereoMatcherSettings> stereoMatcher;
    std::string calibrationFile;  // stereo calibration YAML; checked when the cell is read

    // The scene behind a simulated camera (its URI without "sim:"), or empty.
    std::string simulatedScene() const;
    // The left camera in the frame the robot is commanded in (tool^-1 * mount), when a mount
    // is given; without one the robot is commanded in the camera frame.
    std::optional<Pose> cameraInTool() const;
};

Result<CellFile> parseCellFile(const std::string& jsonText, const std::string& sourceName,
                               const std::string& baseDir);
Result<CellFile> loadCellFile(const std::string& path);
// A built-in cell by name (resources/cells/NAME.json, embedded), or else a file.
Result<CellFile> loadCell(const std::string& nameOrFile);
std::vector<std::string> builtinCellNames();
// The cell as a JSON document, as loadCellFile reads it back.
std::string cellFileToJson(const CellFile& cell);
// The cell of a bare driver URI (--driver, --scenario, the remembered sim:SCENE): the drivers
// and nothing else, so every setting is the driver's report or a documented default.
CellFile cellFromDriverUri(const std::string& uri);

}  // namespace vgr::app
