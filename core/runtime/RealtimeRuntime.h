#pragma once
// The real-time runtime (docs/architecture.md, "Threads"): the cell's loop (CellLoop) on two
// threads, a tracker thread that waits for each new camera frame and runs perception, and a
// control thread that runs the six loops and sends one command per tick. The control thread
// ticks at a fixed rate, and once more as soon as the tracker finishes a frame, so that a
// frame's command does not wait up to a period for the next tick. They talk through
// newest-value mailboxes; the GUI reads coalesced snapshots and sends operator actions as
// messages, so no call here blocks the caller on a worker.

#include "core/runtime/CellLoop.h"
#include "core/runtime/LatencyHistogram.h"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace vgr {

// A frame the runtime lost, as the tracker found it (a version gap at its next take), with what
// tells the causes apart: a slow previous frame (busy longer than a frame period), a tracker
// that woke late (idle long while the frame it took lay waiting), or two deliveries close
// together (both short).
struct FrameLossEvent {
    double atS = 0.0;                 // the robot port's clock, at the take after the gap
    std::uint64_t frames = 0;         // frames lost in this gap
    double previousFrameMs = 0.0;     // the tracker's time on the frame before the gap
    double idleBeforeTakeMs = 0.0;    // from finishing that frame to taking the next
    double takenFrameWaitedMs = 0.0;  // how long the taken frame lay in the mailbox
};

// What the runtime measured since it was made, for soak and latency runs: read it after
// shutdown(), never while the threads run. Each thread writes its own fields, into histograms
// allocated up front, so measuring costs the tick no allocation.
struct RuntimeMeasurements {
    // Tracker thread.
    std::uint64_t framesProcessed = 0;
    std::uint64_t firstFrameSequence = 0;  // of the frames the tracker saw (0: none)
    std::uint64_t lastFrameSequence = 0;
    // The mailbox's versions of the first and last frame the tracker took: the camera
    // published every version between, so a gap is a frame the runtime lost (a newer one took
    // its place before the tracker came for it). A gap in the sequence numbers alone may be the
    // camera's own: a camera that falls behind its frame rate skips captures.
    std::uint64_t firstFrameVersion = 0;
    std::uint64_t lastFrameVersion = 0;
    LatencyHistogram deliveryMs;    // frame capture to the tracker taking it (the camera's own
                                    // delivery latency included)
    LatencyHistogram perceptionMs;  // the tracking stage's own time per frame
    // The first kMaxLossEvents gaps (reserved up front: no allocation on the tracker thread).
    static constexpr std::size_t kMaxLossEvents = 64;
    std::vector<FrameLossEvent> lossEvents;
    // Control thread.
    std::uint64_t controlTicks = 0;  // all of them: scheduled ones and frame ticks
    // Ticks started by a finished frame ahead of the schedule (they have no deadline, so they
    // count in neither the lateness nor the late ticks).
    std::uint64_t frameTicks = 0;
    std::uint64_t lateTicks = 0;          // started more than half a period after their deadline
    LatencyHistogram tickLatenessMs;      // scheduled tick start minus its deadline
    LatencyHistogram captureToCommandMs;  // frame capture to the first command computed from it
    // The pipeline's own share: the camera publishing a frame to the first command computed
    // from it (the tracker's wake-up, perception, the control thread's wake-up and tick).
    LatencyHistogram deliveredToCommandMs;
    // The tracker finishing a frame to the first command computed from it: the control
    // thread's wake-up and the tick (a frame finished during a tick waits for that tick).
    LatencyHistogram processedToCommandMs;
    double lastCommandedCaptureS = -1.0;

    // Frames the camera captured (numbered) between the first and the last the tracker saw.
    std::uint64_t framesCaptured() const {
        return firstFrameSequence ? lastFrameSequence - firstFrameSequence + 1 : 0;
    }
    // Frames the camera delivered into the mailbox over the same span.
    std::uint64_t framesDelivered() const {
        return firstFrameVersion ? lastFrameVersion - firstFrameVersion + 1 : 0;
    }
    // Delivered frames that the tracker never took.
    std::uint64_t framesLost() const {
        return framesDelivered() > framesProcessed ? framesDelivered() - framesProcessed : 0;
    }
};

class RealtimeRuntime final : public CellLoop {
  public:
    RealtimeRuntime(Mailbox<Frame>& frames, Intrinsics intrinsics, RobotPort robot,
                    RuntimeSettings settings);
    ~RealtimeRuntime() override;

    // Called on the tracker thread after each frame's perception (a stereo camera's focus comes
    // from here); set before start().
    void setAfterFrameHook(std::function<void(const TrackingResult&)> hook) {
        afterFrame_ = std::move(hook);
    }

    void start();
    // Stops the robot, then joins both threads (each wakes within 50 ms).
    void shutdown();

    // Real-time (SCHED_FIFO) priority of the control thread, 1..99, asked for by start(); 0
    // (the default) leaves it at normal priority. Needs the right to it (RLIMIT_RTPRIO, an
    // "rtprio" line in limits.conf, or CAP_SYS_NICE); without it the thread runs at normal
    // priority and schedulingNote() says so.
    void setControlThreadPriority(int priority) { controlPriority_ = priority; }
    const std::string& schedulingNote() const { return schedulingNote_; }
    // The same for the tracker thread. Give it a priority below the control thread's: a frame
    // takes milliseconds of perception, which must not delay a tick, but at normal priority a
    // loaded machine starves the tracker and the camera's frames are lost.
    void setTrackerThreadPriority(int priority) { trackerPriority_ = priority; }
    const std::string& trackerSchedulingNote() const { return trackerSchedulingNote_; }
    const RuntimeMeasurements& measurements() const { return measured_; }

  private:
    void trackerLoop();
    void controlLoop();

    Mailbox<Frame>& frames_;
    std::function<void(const TrackingResult&)> afterFrame_;
    std::function<double()> clock_;  // the robot port's, for the latencies
    std::atomic<bool> quit_{false};
    std::thread trackerThread_;
    std::thread controlThread_;
    int controlPriority_ = 0;
    int trackerPriority_ = 0;
    std::string schedulingNote_ = "normal priority";
    std::string trackerSchedulingNote_ = "normal priority";
    RuntimeMeasurements measured_;  // each field written by one thread (see there)
    // The capture time of the newest frame the tracker finished: the control thread's latency
    // reference (a frame finishing during a tick is counted on the next one).
    std::atomic<double> newestProcessedCaptureS_{-1.0};
    // When the tracker finished that frame, on the same clock, and when the camera published
    // it (steady clock, ns). Stored before the capture time and read after it, so they are
    // never older than the frame the control thread counts.
    std::atomic<double> newestProcessedAtS_{-1.0};
    std::atomic<std::int64_t> newestProcessedPublishedNs_{0};
    // The tracker's "a frame is done" to the control thread, which then ticks at once.
    std::mutex tickMutex_;
    std::condition_variable tickWake_;
    bool frameFinished_ = false;  // under tickMutex_
};

}  // namespace vgr
