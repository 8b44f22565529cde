#pragma once
// The closed loop on the simulated cell in lockstep: camera frames, perception, the six loops
// and the simulated robot advance together on the simulated clock, so a run is reproducible from
// its seed. Writes the report (RunReport) and, with --record, the frames and telemetry.

#include "app/CellFile.h"
#include "app/CommandLine.h"
#include "drivers/sim/Scene.h"

namespace vgr::app {

int runClosedLoop(const AppOptions& options, const sim::Scene& scene, const CellFile& cell);

}  // namespace vgr::app
