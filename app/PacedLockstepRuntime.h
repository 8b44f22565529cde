#pragma once
// The simulated cell for the window on the simulated clock: the cell's loop (CellLoop) and the
// simulator stepped in lockstep on one worker thread, frame then tick as the headless runner
// does, and paced so that simulated time never runs ahead of the wall clock. On a busy machine
// the simulated cell runs slower instead of dropping frames and ticks, so what a GUI test
// measures in simulated seconds does not depend on the machine's load. `slowdown` (wall seconds
// per simulated second, at least 1) runs it slower than real time on purpose: under a sanitizer
// the GUI thread is several times slower, and a cell at real time would outrun the operator.

#include "core/runtime/CellLoop.h"
#include "drivers/sim/SimCell.h"

#include <atomic>
#include <memory>
#include <thread>

namespace vgr::app {

class PacedLockstepRuntime final : public CellLoop {
  public:
    // `cell` must be in lockstep (not startRealtime()); `robot`'s clock is the cell's.
    PacedLockstepRuntime(std::shared_ptr<sim::SimCell> cell, Intrinsics intrinsics, RobotPort robot,
                         RuntimeSettings settings, double slowdown = 1.0);
    ~PacedLockstepRuntime() override;

    void start();
    // Stops the robot, then joins the worker (it wakes at least once per control period).
    void shutdown();

  private:
    void run();

    std::shared_ptr<sim::SimCell> cell_;
    Intrinsics intrinsics_;
    double slowdown_ = 1.0;
    std::atomic<bool> quit_{false};
    std::thread worker_;
};

}  // namespace vgr::app
