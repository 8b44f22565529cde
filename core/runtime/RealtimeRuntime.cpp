#include "core/runtime/RealtimeRuntime.h"

#include "core/common/RealtimePriority.h"

#include <chrono>

namespace vgr {

namespace {

constexpr auto kWakeUp = std::chrono::milliseconds(50);

std::int64_t steadyNs(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

}  // namespace

RealtimeRuntime::RealtimeRuntime(Mailbox<Frame>& frames, Intrinsics intrinsics, RobotPort robot,
                                 RuntimeSettings settings)
    : CellLoop(frames, intrinsics, robot, std::move(settings)),
      frames_(frames),
      clock_(std::move(robot.clock)) {
    measured_.lossEvents.reserve(RuntimeMeasurements::kMaxLossEvents);
}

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
    {
        std::lock_guard lock(tickMutex_);
        quit_ = true;  // the tracker wakes within kWakeUp, the control thread now
    }
    tickWake_.notify_all();
    if (trackerThread_.joinable()) trackerThread_.join();
    if (controlThread_.joinable()) controlThread_.join();
}

void RealtimeRuntime::trackerLoop() {
    using Steady = std::chrono::steady_clock;
    std::uint64_t seen = 0;
    Steady::time_point previousStart, previousEnd;
    while (!quit_) {
        // Each frame in turn: after a stall the ones the mailbox kept are caught up on.
        const auto [frame, version, publishedAt] = frames_.waitNext(seen, kWakeUp);
        if (quit_) break;
        if (!frame || version == seen) continue;
        const auto takenAt = Steady::now();
        RuntimeMeasurements& m = measured_;
        if (seen != 0 && version > seen + 1 && m.lossEvents.size() < m.kMaxLossEvents) {
            using Ms = std::chrono::duration<double, std::milli>;
            m.lossEvents.push_back({clock_ ? clock_() : 0.0, version - seen - 1,
                                    Ms(previousEnd - previousStart).count(),
                                    Ms(takenAt - previousEnd).count(),
                                    Ms(takenAt - publishedAt).count()});
        }
        seen = version;
        previousStart = takenAt;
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
        newestProcessedPublishedNs_ = steadyNs(publishedAt);
        newestProcessedCaptureS_ = frame->timestampS;
        previousEnd = Steady::now();
        {
            std::lock_guard lock(tickMutex_);
            frameFinished_ = true;
        }
        tickWake_.notify_one();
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
        // Until the next tick is due or the tracker has finished a frame, whichever is first.
        // The scheduled ticks keep their grid; a frame tick comes between them (the loops and
        // the limits take every tick's own dt).
        {
            std::unique_lock lock(tickMutex_);
            tickWake_.wait_until(lock, next, [&] { return frameFinished_ || quit_.load(); });
            frameFinished_ = false;
        }
        if (quit_) break;
        const auto startedAt = Clock::now();
        const bool scheduled = startedAt >= next;
        if (scheduled) {
            const double lateMs =
                std::chrono::duration<double, std::milli>(startedAt - next).count();
            m.tickLatenessMs.record(lateMs);
            if (lateMs > 0.5 * periodMs) ++m.lateTicks;
        } else {
            ++m.frameTicks;
        }
        const double captureS = newestProcessedCaptureS_;
        const double processedAtS = newestProcessedAtS_;
        const std::int64_t publishedNs = newestProcessedPublishedNs_;
        const ControlOutput out =
            controlTick(sampleRobot(), scheduled ? TickKind::Scheduled : TickKind::OnFrame);
        ++m.controlTicks;
        // The first command computed from a frame: capture to the command on its way.
        if (out.command && captureS > m.lastCommandedCaptureS && clock_) {
            m.lastCommandedCaptureS = captureS;
            const double nowS = clock_();
            m.captureToCommandMs.record(1000.0 * (nowS - captureS));
            m.processedToCommandMs.record(1000.0 * (nowS - processedAtS));
            m.deliveredToCommandMs.record(
                1e-6 * static_cast<double>(steadyNs(Clock::now()) - publishedNs));
        }
        if (scheduled) {
            next += period;
            if (next < startedAt - 5 * period) next = startedAt;  // fell far behind: no burst
        }
    }
}

}  // namespace vgr
