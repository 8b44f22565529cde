#pragma once
// Turns the command line's scenario options into a scene ready to run.

#include "app/CommandLine.h"
#include "core/common/Status.h"
#include "drivers/sim/Scene.h"

namespace vgr::app {

inline constexpr const char* kDefaultScenario = "paper-tracking";

// Loads the scene (built-in name or file) and applies --target-speed and --target.
Result<sim::Scene> loadScenario(const AppOptions& options);

}  // namespace vgr::app
