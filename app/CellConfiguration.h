#pragma once
// Everything the runtime is configured with for one cell: gains, safety limits, perception and
// control settings, from the cell file, the command line and what the drivers report.

#include "app/CellFile.h"
#include "app/CommandLine.h"
#include "core/control/PidGains.h"
#include "core/control/SafetyLimits.h"
#include "core/perception/PerceptionConfig.h"
#include "core/runtime/CellLoop.h"
#include "core/runtime/ControlStage.h"
#include "drivers/Robot.h"
#include "drivers/sim/Scene.h"

#include <nlohmann/json.hpp>

#include <optional>

namespace vgr::app {

struct CellConfiguration {
    GainProfile gains;
    std::string gainsSource;  // the profile's name or file, for reports
    SafetyLimits limits;
    PerceptionConfig perception;
    ControlSettings control;
    double settleS = 1.0;  // reports summarize errors from this long after tracking starts
    // Contour following measures the slant this far ahead (at the set speed), about the loops'
    // latency plus the orientation loops' time constant.
    double contourPreviewS = 0.25;
    // The camera's pose in the frame the robot is commanded in, when that is not the camera
    // (a calibrated mount: the cell's mount, or --camera-mount): the loops then see and command
    // the camera through it.
    std::optional<Pose> cameraMount;
};

// `reported` is what the robot driver says the arm can do (Robot::capabilities); it gives the
// limits and the latency a cell file leaves out.
Result<CellConfiguration> makeCellConfiguration(const AppOptions& options, const CellFile& cell,
                                                const std::optional<RobotCapabilities>& reported);

// What the cell's loop runs on: perception, control, limits, gains and the contour preview.
RuntimeSettings runtimeSettings(const CellConfiguration& config);
// The loop's port to a robot driver, on `clock` (the clock of its states and frames).
RobotPort robotPort(std::shared_ptr<Robot> robot, std::function<double()> clock);

}  // namespace vgr::app
