#include "core/control/TargetLossPolicy.h"

#include <algorithm>
#include <cmath>

namespace vgr {

const char* toString(TargetLossState state) {
    switch (state) {
        case TargetLossState::Tracking:
            return "tracking";
        case TargetLossState::Holding:
            return "holding";
        case TargetLossState::Lost:
            return "lost";
        case TargetLossState::Stopped:
            return "stopped";
    }
    return "unknown";
}

TargetLossPolicy::TargetLossPolicy(double holdS, double stopAfterS)
    : holdS_(std::isfinite(holdS) ? std::max(holdS, 0.0) : 0.0),
      stopAfterS_(std::isfinite(stopAfterS) ? std::max(stopAfterS, holdS_) : holdS_) {}

TargetLossState TargetLossPolicy::update(bool targetSeen, double nowS, bool followingPrediction) {
    if (state_ == TargetLossState::Stopped) return state_;
    if (!std::isfinite(nowS)) targetSeen = false;  // a broken clock must not look like a target
    if (targetSeen) {
        lost_ = false;
        lostForS_ = 0.0;
        state_ = TargetLossState::Tracking;
        return state_;
    }
    if (!lost_) {
        lost_ = true;
        lostSinceS_ = std::isfinite(nowS) ? nowS : 0.0;
    }
    if (std::isfinite(nowS)) lostForS_ = std::max(0.0, nowS - lostSinceS_);
    if (lostForS_ > stopAfterS_)
        state_ = TargetLossState::Stopped;
    else if (lostForS_ > holdS_ && !followingPrediction)
        state_ = TargetLossState::Lost;
    else
        state_ = TargetLossState::Holding;
    return state_;
}

void TargetLossPolicy::reset() {
    state_ = TargetLossState::Tracking;
    lost_ = false;
    lostForS_ = 0.0;
}

}  // namespace vgr
