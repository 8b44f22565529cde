#pragma once
// One connected cell for the window: the drivers built from a URI, started, and the real-time
// runtime on top of them. Destroying it stops the robot and joins every thread.

#include "app/CellConfiguration.h"
#include "app/PacedLockstepRuntime.h"
#include "core/recording/PlaybackTransport.h"
#include "core/runtime/RealtimeRuntime.h"
#include "drivers/DriverFactory.h"
#include "drivers/sim/SimCell.h"

#include <opencv2/core/types.hpp>

#include <functional>
#include <memory>
#include <string>

namespace vgr::app {

class CellSession {
  public:
    // Builds and starts everything, or says what failed; nothing is left running on failure.
    // `uri` is "cell:NAME_OR_FILE" (a cell file, or a built-in cell) or a bare driver URI
    // (sim:SCENE, playback:DIR; with --robot's arm, if given).
    static Result<std::unique_ptr<CellSession>> open(const std::string& uri,
                                                     const AppOptions& options);
    static Result<std::unique_ptr<CellSession>> open(const CellFile& cell,
                                                     const AppOptions& options);
    ~CellSession();

    OperatorSession& session() { return *loop_; }
    // Whether the cell runs on the simulated clock (AppOptions::simulatedClock), stepped in
    // lockstep; else on the steady clock, on the runtime's threads.
    bool simulatedClock() const { return lockstep_ != nullptr; }
    const std::string& uri() const { return uri_; }
    // The cell as it was opened, and the configuration the runtime started with.
    const CellFile& cellFile() const { return cellFile_; }
    const CellConfiguration& configuration() const { return config_; }
    // The cell as the operator has it now: the gains they tuned in the window, and the limits,
    // watchdog ages and perception settings the runtime runs on, written out in full.
    CellFile currentCell() const;
    // The simulated cell behind the drivers (its ground truth), or nullptr for real hardware.
    const std::shared_ptr<sim::SimCell>& simCell() const { return simulator_; }
    // Moves the simulated cell's hand-moved target to under a pixel; empty when the cell has
    // none (real hardware, or a scene without a track target).
    std::function<void(cv::Point2i)> handTargetMover() const;
    // The camera driver (the window's recorder reads its frames).
    const std::shared_ptr<Camera>& camera() const { return drivers_.camera; }
    // The transport of a playback camera (playback:DIR); nullptr for any other camera.
    PlaybackTransport* playback() const;

  private:
    CellSession() = default;

    std::string uri_;
    CellFile cellFile_;
    CellConfiguration config_;
    DriverSet drivers_;
    std::shared_ptr<sim::SimCell> simulator_;  // what only the simulated cell has
    // One of the two runs the loop: real time, or the simulated cell in lockstep.
    std::unique_ptr<RealtimeRuntime> realtime_;
    std::unique_ptr<PacedLockstepRuntime> lockstep_;
    CellLoop* loop_ = nullptr;
};

}  // namespace vgr::app
