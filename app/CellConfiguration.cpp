#include "app/CellConfiguration.h"

#include "core/calibration/HandEyeCalibrationFile.h"

#include <algorithm>

namespace vgr::app {

Result<CellConfiguration> makeCellConfiguration(const AppOptions& options,
                                                const sim::Scene& scene) {
    CellConfiguration c;
    auto gains = loadGainProfile(options.gains);
    if (!gains) return Result<CellConfiguration>::failure("--gains: " + gains.error());
    c.gains = gains.value();
    // The loops tick at 100 Hz; a profile tuned at another rate resamples itself (AxisController).
    c.control.rateHz = 100.0;
    // A set distance given on the command line is the one for every mode; otherwise contours run
    // closer than tracking (ControlSettings).
    if (options.standoffMm)
        c.control.standoffMm = c.control.contourStandoffMm = *options.standoffMm;
    c.control.robotLatencyS = scene.robot.latencyS;

    // The cell's limits: the robot's workspace, and speeds a little inside what it can do, so
    // the controller, not the arm, is what limits a command.
    const sim::RobotModel& r = scene.robot;
    c.limits.workspaceMin = r.workspaceMinMm;
    c.limits.workspaceMax = r.workspaceMaxMm;
    c.limits.maxLinearSpeed = 0.9 * r.maxLinearSpeedMmS;
    c.limits.maxLinearAcceleration = 0.9 * r.maxLinearAccelMmS2;
    c.limits.maxAngularSpeed = 0.9 * r.maxAngularSpeedRadS;
    c.limits.maxAngularAcceleration = 0.9 * r.maxAngularAccelRadS2;
    c.limits.maxLinearStepPerTick = c.limits.maxLinearSpeed / c.control.rateHz;
    if (Status s = validate(c.limits, "cell limits of scene '" + scene.name + "'"); !s)
        return Result<CellConfiguration>::failure(s.message());
    if (!options.cameraMountPath.empty()) {
        auto mount = calib::readCameraMount(options.cameraMountPath);
        if (!mount) return Result<CellConfiguration>::failure("--camera-mount: " + mount.error());
        c.cameraMount = mount.value();
    }
    return c;
}

nlohmann::json cameraJson(const sim::Scene& scene) {
    const auto& cam = scene.camera;
    return {{"width", cam.width},
            {"height", cam.height},
            {"fx", cam.focalPx},
            {"fy", cam.focalPx},
            {"cx", (cam.width - 1) / 2.0},
            {"cy", (cam.height - 1) / 2.0},
            {"baseline_mm", cam.baselineMm},
            {"fps", cam.fps}};
}

}  // namespace vgr::app
