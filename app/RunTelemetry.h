#pragma once
// The lines of a recording's telemetry.jsonl: one per camera frame (what perception reported,
// its velocity and acceleration estimate, and the truth) and one per control tick (the tool
// pose, the command, what the servo measured, its loops' output, integrals and feed-forward,
// and which limits cut the command). README, "Headless runs", lists the fields.

#include "core/perception/TargetObservation.h"
#include "core/robot/RobotTypes.h"
#include "core/runtime/ControlStage.h"
#include "drivers/sim/SimCell.h"

#include <string>

namespace vgr::app {

std::string frameTelemetryLine(const Frame& frame, const TargetObservation& observation,
                               const sim::CellTruth* truth, const std::string& targetName);
std::string tickTelemetryLine(double t, const RobotState& robot, const ControlStage& control,
                              const ControlOutput& out);

}  // namespace vgr::app
