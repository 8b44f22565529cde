#include "core/runtime/RealtimeRuntime.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cstring>

namespace vgr {

namespace {

constexpr auto kWakeUp = std::chrono::milliseconds(50);

// SCHED_FIFO at `priority` for `thread`, where the user has the right to it; the answer says
// what the thread got, and how to grant the right when it was refused.
std::string raiseToRealtimePriority(std::thread& thread, int priority) {
    if (priority <= 0) return "normal priority";
    sched_param param{};
    param.sched_priority = std::clamp(priority, sched_get_priority_min(SCHED_FIFO),
                                      sched_get_priority_max(SCHED_FIFO));
    const int error = pthread_setschedparam(thread.native_handle(), SCHED_FIFO, &param);
    if (error == 0) return "real-time priority " + std::to_string(param.sched_priority);
    return "normal priority: real-time priority " + std::to_string(param.sched_priority) +
           " refused (" + std::strerror(error) +
           "); grant it with an 'rtprio' line in /etc/security/limits.conf (README)";
}

}  // namespace

RealtimeRuntime::RealtimeRuntime(Mailbox<Frame>& frames, Intrinsics intrinsics, RobotPort robot,
                                 RuntimeSettings settings)
    : CellLoop(frames, intrinsics, robot, std::move(settings)),
      frames_(frames),
      clock_(std::move(robot.clock)) {}

RealtimeRuntime::~RealtimeRuntime() { shutdown(); }

void RealtimeRuntime::start() {
    if (trackerThread_.joinable()) return;
    quit_ = false;
    trackerThread_ = std::thread([this] { trackerLoop(); });
    controlThread_ = std::thread([this] { controlLoop(); });
    schedulingNote_ = raiseToRealtimePriority(controlThread_, controlPriority_);
    trackerSchedulingNote_ = raiseToRealtimePriority(trackerThread_, trackerPriority_);
}

void RealtimeRuntime::shutdown() {
    if (!trackerThread_.joinable() && !controlThread_.joinable()) return;
    stopRobotNow();
    quit_ = true;  // both loops wake within kWakeUp or one control period
    if (trackerThread_.joinable()) trackerThread_.join();
    if (controlThread_.joinable()) controlThread_.join();
}

void RealtimeRuntime::trackerLoop() {
    std::uint64_t seen = 0;
    while (!quit_) {
        auto [frame, version] = frames_.waitNewer(seen, kWakeUp);
        if (quit_) break;
        if (!frame || version == seen) continue;
        seen = version;
        RuntimeMeasurements& m = measured_;
        if (clock_) m.deliveryMs.record(1000.0 * (clock_() - frame->timestampS));
        if (m.firstFrameSequence == 0) m.firstFrameSequence = frame->sequence;
        m.lastFrameSequence = frame->sequence;
        if (m.firstFrameVersion == 0) m.firstFrameVersion = version;
        m.lastFrameVersion = version;
        ++m.framesProcessed;
        const TrackingResult result = processFrame(*frame);
        if (afterFrame_) afterFrame_(result);
        if (result.perceptionMs) m.perceptionMs.record(*result.perceptionMs);
        if (clock_) newestProcessedAtS_ = clock_();
        newestProcessedCaptureS_ = frame->timestampS;
    }
}

void RealtimeRuntime::controlLoop() {
    using Clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / settings().control.rateHz));
    auto next = Clock::now();
    const double periodMs = 1000.0 / settings().control.rateHz;
    RuntimeMeasurements& m = measured_;
    while (!quit_) {
        const double lateMs =
            std::chrono::duration<double, std::milli>(Clock::now() - next).count();
        m.tickLatenessMs.record(lateMs);
        if (lateMs > 0.5 * periodMs) ++m.lateTicks;
        const double captureS = newestProcessedCaptureS_;
        const double processedAtS = newestProcessedAtS_;
        const ControlOutput out = controlTick(sampleRobot());
        ++m.controlTicks;
        // The first command computed from a frame: capture to the command on its way.
        if (out.command && captureS > m.lastCommandedCaptureS && clock_) {
            m.lastCommandedCaptureS = captureS;
            const double nowS = clock_();
            m.captureToCommandMs.record(1000.0 * (nowS - captureS));
            m.processedToCommandMs.record(1000.0 * (nowS - processedAtS));
        }
        next += period;
        const auto nowWall = Clock::now();
        if (next < nowWall - 5 * period) next = nowWall;  // fell far behind: do not burst
        std::this_thread::sleep_until(next);
    }
}

}  // namespace vgr
