#pragma once
// Headless runs on the simulated cell: lockstep on the simulated clock by default, so a run is
// reproducible from its seed. Returns the process exit code.

#include "app/CommandLine.h"

namespace vgr::app {

int runHeadless(const AppOptions& options);

}  // namespace vgr::app
