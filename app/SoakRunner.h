#pragma once
// --headless --realtime --soak S: the threaded runtime (RealtimeRuntime's tracker and control
// threads) on the real-time simulated cell for S seconds, tracking the scene's target, as the
// window runs it. Prints, and writes into --report, what a long run must show: resident memory
// at the start and the end and its slope, frames delivered, processed and dropped, control
// ticks and those late by more than half a period, tick jitter, capture-to-command latency and
// perception time.

#include "app/CellFile.h"
#include "app/CommandLine.h"
#include "drivers/sim/Scene.h"

namespace vgr::app {

int runSoak(const AppOptions& options, const sim::Scene& scene, const CellFile& cell);

}  // namespace vgr::app
