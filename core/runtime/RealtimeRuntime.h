#pragma once
// The real-time runtime (docs/architecture.md, "Threads"): the cell's loop (CellLoop) on two
// threads, a tracker thread that waits for each new camera frame and runs perception, and a
// control thread at a fixed rate that runs the six loops and sends one command per tick. They
// talk through newest-value mailboxes; the GUI reads coalesced snapshots and sends operator
// actions as messages, so no call here blocks the caller on a worker.

#include "core/runtime/CellLoop.h"

#include <atomic>
#include <thread>

namespace vgr {

class RealtimeRuntime final : public CellLoop {
  public:
    RealtimeRuntime(Mailbox<Frame>& frames, Intrinsics intrinsics, RobotPort robot,
                    RuntimeSettings settings);
    ~RealtimeRuntime() override;

    void start();
    // Stops the robot, then joins both threads (each wakes at least every 50 ms).
    void shutdown();

  private:
    void trackerLoop();
    void controlLoop();

    Mailbox<Frame>& frames_;
    std::atomic<bool> quit_{false};
    std::thread trackerThread_;
    std::thread controlThread_;
};

}  // namespace vgr
