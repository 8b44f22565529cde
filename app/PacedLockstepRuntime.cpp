#include "app/PacedLockstepRuntime.h"

#include "app/StereoMatcherFocus.h"

#include <algorithm>
#include <chrono>

namespace vgr::app {

PacedLockstepRuntime::PacedLockstepRuntime(std::shared_ptr<sim::SimCell> cell,
                                           Intrinsics intrinsics, RobotPort robot,
                                           RuntimeSettings settings, double slowdown)
    : CellLoop(cell->camera()->frames(), intrinsics, std::move(robot), std::move(settings)),
      cell_(std::move(cell)),
      intrinsics_(intrinsics),
      slowdown_(std::max(1.0, slowdown)) {}

PacedLockstepRuntime::~PacedLockstepRuntime() { shutdown(); }

void PacedLockstepRuntime::start() {
    if (worker_.joinable()) return;
    quit_ = false;
    worker_ = std::thread([this] { run(); });
}

void PacedLockstepRuntime::shutdown() {
    if (!worker_.joinable()) return;
    stopRobotNow();
    quit_ = true;
    worker_.join();
}

void PacedLockstepRuntime::run() {
    using Clock = std::chrono::steady_clock;
    const double tickS = 1.0 / settings().control.rateHz;
    // Simulated time `t` is due at wallStart + t * slowdown; when the machine falls behind,
    // wallStart moves on instead, so the cell never bursts to catch up.
    auto wallStart = Clock::now();
    const double t0 = cell_->now();
    sampleRobot();  // the pose the first frame was taken from
    for (long k = 1; !quit_; ++k) {
        const double t = t0 + static_cast<double>(k) * tickS;
        const auto due = wallStart + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>((t - t0) * slowdown_));
        const auto now = Clock::now();
        if (due > now)
            std::this_thread::sleep_until(due);
        else
            wallStart += now - due;
        const auto delivered = cell_->advanceTo(t);
        const RobotSample sample = sampleRobot();
        for (const auto& frame : delivered) {
            const TrackingResult result = processFrame(*frame);
            focusStereoMatcher(*cell_->camera(), result.observation.get(), intrinsics_);
        }
        controlTick(sample);
    }
}

}  // namespace vgr::app
