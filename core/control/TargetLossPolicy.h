#pragma once
// What to do while the tracked target is not seen. A loss up to holdS (a dropped frame, a brief
// occlusion) holds silently; beyond it the target is reported lost while still holding and
// re-acquisition still resumes tracking; beyond stopAfterS tracking stops, until reset().

#include "core/control/SafetyLimits.h"

namespace vgr {

enum class TargetLossState { Tracking, Holding, Lost, Stopped };
const char* toString(TargetLossState state);

class TargetLossPolicy {
  public:
    TargetLossPolicy(double holdS, double stopAfterS);
    explicit TargetLossPolicy(const SafetyLimits& limits = {})
        : TargetLossPolicy(limits.targetLossHoldS, limits.targetLossStopAfterS) {}

    // While the loops follow the track's prediction through a short full hide the target is
    // not seen, but the state stays Holding: the loss timer runs on from the last measurement.
    TargetLossState update(bool targetSeen, double nowS, bool followingPrediction = false);
    void reset();

    TargetLossState state() const { return state_; }
    double lostForS() const { return lostForS_; }
    double holdS() const { return holdS_; }
    double stopAfterS() const { return stopAfterS_; }

  private:
    double holdS_;
    double stopAfterS_;
    TargetLossState state_ = TargetLossState::Tracking;
    bool lost_ = false;
    double lostSinceS_ = 0.0;
    double lostForS_ = 0.0;
};

}  // namespace vgr
