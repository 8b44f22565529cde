#include "core/control/StalenessWatchdog.h"

#include <cmath>
#include <limits>

namespace vgr {
namespace {

double sanitiseAge(double age) {
    return (std::isfinite(age) && age >= 0.0) ? age : std::numeric_limits<double>::infinity();
}

}  // namespace

const char* toString(WatchdogVerdict verdict) {
    switch (verdict) {
        case WatchdogVerdict::Run:
            return "run";
        case WatchdogVerdict::Hold:
            return "hold";
        case WatchdogVerdict::Stop:
            return "stop";
    }
    return "unknown";
}

WatchdogVerdict StalenessWatchdog::evaluate(double observationAgeS, double robotStateAgeS) {
    const double obs = sanitiseAge(observationAgeS);
    const double robot = sanitiseAge(robotStateAgeS);
    if (!stopped_) {
        if (robot > limits_.robotStateStopAgeS) {
            stopped_ = true;
            cause_ = StaleSource::RobotState;
        } else if (obs > limits_.observationStopAgeS) {
            stopped_ = true;
            cause_ = StaleSource::Observation;
        }
    }
    if (stopped_) return WatchdogVerdict::Stop;
    if (robot > limits_.robotStateHoldAgeS || obs > limits_.observationHoldAgeS) {
        cause_ =
            robot > limits_.robotStateHoldAgeS ? StaleSource::RobotState : StaleSource::Observation;
        ++holdTicks_;
        return WatchdogVerdict::Hold;
    }
    cause_ = StaleSource::None;
    return WatchdogVerdict::Run;
}

void StalenessWatchdog::reset() {
    stopped_ = false;
    cause_ = StaleSource::None;
}

}  // namespace vgr
