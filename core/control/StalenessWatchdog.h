#pragma once
// Decides, each control tick, whether the data the loops run on is fresh enough. An observation
// or robot state older than its hold age makes the controller hold (controlled stop, loops
// frozen); older than its stop age, it stops, and the stop stays until reset() (the operator
// restarts). It never lets the controller extrapolate an old observation forever.

#include "core/control/SafetyLimits.h"

#include <cstdint>

namespace vgr {

enum class WatchdogVerdict { Run, Hold, Stop };
const char* toString(WatchdogVerdict verdict);

enum class StaleSource { None, Observation, RobotState };

class StalenessWatchdog {
  public:
    explicit StalenessWatchdog(const SafetyLimits& limits = {}) : limits_(limits) {}
    void setLimits(const SafetyLimits& limits) { limits_ = limits; }
    const SafetyLimits& limits() const { return limits_; }

    // Ages in seconds; a negative or non-finite age counts as infinitely old.
    WatchdogVerdict evaluate(double observationAgeS, double robotStateAgeS);
    void reset();

    bool stopped() const { return stopped_; }
    // What made the last verdict Hold or Stop.
    StaleSource cause() const { return cause_; }
    std::uint64_t holdTicks() const { return holdTicks_; }

  private:
    SafetyLimits limits_;
    bool stopped_ = false;
    StaleSource cause_ = StaleSource::None;
    std::uint64_t holdTicks_ = 0;
};

}  // namespace vgr
