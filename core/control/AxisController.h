#pragma once
// One PID loop for one axis. The output is a velocity command (mm/s or rad/s) and the gains are
// per unit error per second (kp 1/s, ki 1/s^2, kd dimensionless), so the same gains hold at any
// control rate; dt is passed to every update.
//
// - Derivative acts on the low-pass-filtered measurement, not on the error, so a set-point step
//   gives no derivative kick.
// - Anti-windup by conditional integration: while the output is limited (magnitude or rate) the
//   integrator does not grow in the direction that drives it further into the limit.
// - enable(currentOutput) makes the next output equal currentOutput (bumpless): the integrator
//   absorbs the difference. With ki = 0 that offset bleeds away over kBumplessBleedS.
// - Set-point weight b acts on set-point CHANGES only: the loop runs on a reference
//   r_f = b r + (1 - b) lowpass_Ti(r), Ti = kp / ki. From r to u this is exactly the classic
//   kp (b r - y) + ki integral(r - y), but without its steady-state pull toward b r, which on an
//   integrating axis with a non-zero operating point (the standoff) would move the tool. With
//   ki = 0 there is nothing to restore the level, so b is ignored.
// - When asked (setSwitchOnToProportional), the error at switch-on (after reset or enable) is
//   left to the proportional term: the integrator integrates the error less what is left of
//   the switch-on error on the proportional loop's own pace, exp(-kp t).
// - hold(): output zero, integrator frozen (an axis whose measurement is not trusted).
// - An optional compute rate makes the loop compute only every 1/rate seconds and hold its
//   output in between, as a sampled loop at that rate (used for per-sample gain profiles).
// No allocation, no I/O: safe to call in the control tick.

#include "core/control/PidGains.h"

namespace vgr {

class AxisController {
  public:
    static constexpr double kBumplessBleedS = 0.5;

    explicit AxisController(const PidGains& gains = {}, double computeRateHz = 0.0);

    // Keeps the loop state; call enable(output()) afterwards for a bumpless gain change.
    void setGains(const PidGains& gains) { gains_ = gains; }
    const PidGains& gains() const { return gains_; }
    // 0 (or anything not finite and positive) = compute on every update.
    void setComputeRate(double hz);

    double update(double setpoint, double measurement, double dt);
    double hold();
    // The command this tick's output went into was cut by a limit downstream (the safety
    // limiter's speed or acceleration): the integration of this tick is taken back, as the
    // loop's own limits do, so the integrator does not wind up behind a clamp it cannot see.
    void rejectLastIntegration();
    // A feed-forward of `feedForward` starts to drive this axis beside the loop: the share of it
    // that the integrator carried until now (of the same sign, up to its size) leaves the
    // integrator, so that the command does not count it twice.
    void handOverToFeedForward(double feedForward);
    void enable(double currentOutput);
    // Whether the error at switch-on is left to the proportional term (see above). On for
    // tracking, where a target is picked off centre or turned; off for step tests, auto-tune and
    // contours, whose figures are the loop's own response to a step.
    void setSwitchOnToProportional(bool on) { switchOnToProportional_ = on; }
    void reset();

    double output() const { return output_; }
    double integral() const { return integral_; }
    // True when the last computed output was limited (magnitude or rate).
    bool limited() const { return limited_; }
    // Updates refused because an input was not finite (they held the axis instead).
    unsigned long rejectedInputs() const { return rejectedInputs_; }

  private:
    double compute(double setpoint, double measurement, double dt);

    PidGains gains_;
    double computePeriodS_ = 0.0;
    double pendingS_ = 0.0;
    double integral_ = 0.0;
    double lastIntegration_ = 0.0;  // added to integral_ by the last compute()
    double filtered_ = 0.0;
    double referenceLowPass_ = 0.0;
    bool referencePrimed_ = false;
    bool switchOnToProportional_ = false;
    bool switchOnPending_ = true;  // the next compute takes the switch-on error
    double switchOnOffset_ = 0.0;  // what is left of it on the proportional term's pace
    double output_ = 0.0;
    bool primed_ = false;           // filtered_ holds a measurement
    bool bumplessPending_ = false;  // next compute aligns the output to output_
    bool limited_ = false;
    unsigned long rejectedInputs_ = 0;
};

}  // namespace vgr
