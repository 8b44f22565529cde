#include "app/CellConfiguration.h"

#include "core/calibration/HandEyeCalibrationFile.h"
#include "drivers/RobotLimits.h"

#include <algorithm>

namespace vgr::app {

namespace {

void copyMotionLimits(const SafetyLimits& from, SafetyLimits& to) {
    to.workspaceMin = from.workspaceMin;
    to.workspaceMax = from.workspaceMax;
    to.maxLinearSpeed = from.maxLinearSpeed;
    to.maxAngularSpeed = from.maxAngularSpeed;
    to.maxLinearAcceleration = from.maxLinearAcceleration;
    to.maxAngularAcceleration = from.maxAngularAcceleration;
    to.maxLinearStepPerTick = from.maxLinearStepPerTick;
    to.maxAngularStepPerTick = from.maxAngularStepPerTick;
}

void copyWatchdogTimes(const SafetyLimits& from, SafetyLimits& to) {
    to.observationHoldAgeS = from.observationHoldAgeS;
    to.observationStopAgeS = from.observationStopAgeS;
    to.robotStateHoldAgeS = from.robotStateHoldAgeS;
    to.robotStateStopAgeS = from.robotStateStopAgeS;
    to.targetLossHoldS = from.targetLossHoldS;
    to.targetLossStopAfterS = from.targetLossStopAfterS;
    to.predictionFollowMaxS = from.predictionFollowMaxS;
}

}  // namespace

Result<CellConfiguration> makeCellConfiguration(const AppOptions& options, const CellFile& cell,
                                                const std::optional<RobotCapabilities>& reported) {
    using R = Result<CellConfiguration>;
    CellConfiguration c;
    // --gains overrides the cell's profile; a cell that names none runs "default".
    if (!options.gains.empty()) {
        auto gains = loadGainProfile(options.gains);
        if (!gains) return R::failure("--gains: " + gains.error());
        c.gains = gains.value();
        c.gainsSource = options.gains;
    } else if (cell.gains) {
        c.gains = *cell.gains;
        c.gainsSource = cell.gains->name.empty() ? cell.source : cell.gains->name;
    } else {
        c.gainsSource = cell.gainsProfile.empty() ? std::string("default") : cell.gainsProfile;
        auto gains = loadGainProfile(c.gainsSource);
        if (!gains) return R::failure(cell.source + ": gains: " + gains.error());
        c.gains = gains.value();
    }
    // The loops tick at 100 Hz; a profile tuned at another rate resamples itself (AxisController).
    c.control.rateHz = 100.0;
    // A set distance given on the command line is the one for every mode; otherwise contours run
    // closer than tracking (ControlSettings).
    if (options.standoffMm)
        c.control.standoffMm = c.control.contourStandoffMm = *options.standoffMm;
    if (cell.robotLatencyS)
        c.control.robotLatencyS = *cell.robotLatencyS;
    else if (reported)
        c.control.robotLatencyS = reported->latencyS;

    if (cell.motionLimits)
        copyMotionLimits(*cell.motionLimits, c.limits);
    else if (reported)
        limitsWithinArm(*reported, c.control.rateHz, c.limits);
    else if (cell.robotUri.empty())
        ;  // no robot (a playback): nothing is commanded, the defaults stand
    else
        return R::failure(cell.source +
                          ": limits: missing required field (the robot driver reports no limits "
                          "of its own)");
    if (cell.watchdog) copyWatchdogTimes(*cell.watchdog, c.limits);
    if (Status s = validate(c.limits, cell.source + ": limits"); !s) return R::failure(s.message());

    if (cell.perception) c.perception = *cell.perception;
    if (!options.cameraMountPath.empty()) {
        auto mount = calib::readCameraMount(options.cameraMountPath);
        if (!mount) return R::failure("--camera-mount: " + mount.error());
        c.cameraMount = mount.value();
    } else {
        c.cameraMount = cell.cameraInTool();
    }
    return c;
}

RuntimeSettings runtimeSettings(const CellConfiguration& config) {
    RuntimeSettings settings;
    settings.perception = config.perception;
    settings.control = config.control;
    settings.limits = config.limits;
    settings.gains = config.gains;
    settings.contourPreviewS = config.contourPreviewS;
    return settings;
}

RobotPort robotPort(std::shared_ptr<Robot> robot, std::function<double()> clock) {
    RobotPort port;
    port.clock = std::move(clock);
    port.state = [robot] { return robot->state(); };
    port.send = [robot](const RobotCommand& c) { return robot->send(c); };
    port.stopNow = [robot] { robot->stopNow(); };
    port.enable = [robot] { return robot->setEnabled(true); };
    port.linkStatus = [robot] { return robot->linkStatus(); };
    return port;
}

}  // namespace vgr::app
