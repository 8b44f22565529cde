#include "core/runtime/RealtimeRuntime.h"

#include <chrono>

namespace vgr {

namespace {

constexpr auto kWakeUp = std::chrono::milliseconds(50);

}  // namespace

RealtimeRuntime::RealtimeRuntime(Mailbox<Frame>& frames, Intrinsics intrinsics, RobotPort robot,
                                 RuntimeSettings settings)
    : CellLoop(frames, intrinsics, std::move(robot), std::move(settings)), frames_(frames) {}

RealtimeRuntime::~RealtimeRuntime() { shutdown(); }

void RealtimeRuntime::start() {
    if (trackerThread_.joinable()) return;
    quit_ = false;
    trackerThread_ = std::thread([this] { trackerLoop(); });
    controlThread_ = std::thread([this] { controlLoop(); });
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
        processFrame(*frame);
    }
}

void RealtimeRuntime::controlLoop() {
    using Clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / settings().control.rateHz));
    auto next = Clock::now();
    while (!quit_) {
        controlTick(sampleRobot());
        next += period;
        const auto nowWall = Clock::now();
        if (next < nowWall - 5 * period) next = nowWall;  // fell far behind: do not burst
        std::this_thread::sleep_until(next);
    }
}

}  // namespace vgr
