#pragma once
// Everything the runtime is configured with for one cell: gains, safety limits, perception and
// control settings, derived from the command line and the scene.

#include "app/CommandLine.h"
#include "core/control/PidGains.h"
#include "core/control/SafetyLimits.h"
#include "core/perception/PerceptionConfig.h"
#include "core/runtime/ControlStage.h"
#include "drivers/sim/Scene.h"

#include <nlohmann/json.hpp>

#include <optional>

namespace vgr::app {

struct CellConfiguration {
    GainProfile gains;
    SafetyLimits limits;
    PerceptionConfig perception;
    ControlSettings control;
    double settleS = 1.0;  // reports summarize errors from this long after tracking starts
    // Contour following measures the slant this far ahead (at the set speed), about the loops'
    // latency plus the orientation loops' time constant.
    double contourPreviewS = 0.25;
    // The camera's pose in the flange, when the robot is commanded in the flange frame (a
    // calibrated mount, --camera-mount): the loops then see and command the camera through it.
    std::optional<Pose> cameraMount;
};

Result<CellConfiguration> makeCellConfiguration(const AppOptions& options, const sim::Scene& scene);
nlohmann::json cameraJson(const sim::Scene& scene);

}  // namespace vgr::app
