#pragma once
// The target's own yaw rate, for the control's angular feed-forward: a least-squares line
// through the yaws of its last clean views against time, in a frame that does not turn with
// the camera. The rate is given only where the fit tells a turn from the measurement's noise
// (its slope beyond three standard errors), so a target that does not turn gets none and the
// yaw loop works on its error alone, as it always did.

#include <cstddef>
#include <deque>
#include <optional>

namespace vgr {

class YawRateFit {
  public:
    void reset();
    // Since the last frame the camera's motion turned a fixed target's image yaw by `deltaRad`.
    void cameraTurned(double deltaRad);
    // The yaw of a clean view (whole target, yaw trusted) at `timeS`, in the camera frame.
    void add(double timeS, double yawRad);
    // The target's own yaw rate about the camera's optical axis at `nowS` (rad/s); nothing
    // before enough clean views, when the newest is too old (hidden), or when the fitted slope
    // is not significant.
    std::optional<double> rateRadS(double nowS) const;

  private:
    struct Sample {
        double timeS;
        double yawRad;  // continuous, without the camera's own turning
    };
    std::deque<Sample> samples_;
    double cameraTurnRad_ = 0.0;  // the camera's turning since the reset
};

}  // namespace vgr
