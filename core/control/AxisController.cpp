#include "core/control/AxisController.h"

#include <algorithm>
#include <cmath>

namespace vgr {

AxisController::AxisController(const PidGains& gains, double computeRateHz) : gains_(gains) {
    setComputeRate(computeRateHz);
}

void AxisController::setComputeRate(double hz) {
    computePeriodS_ = (std::isfinite(hz) && hz > 0.0) ? 1.0 / hz : 0.0;
    pendingS_ = 0.0;
}

void AxisController::reset() {
    pendingS_ = 0.0;
    integral_ = 0.0;
    lastIntegration_ = 0.0;
    filtered_ = 0.0;
    referenceLowPass_ = 0.0;
    referencePrimed_ = false;
    switchOnPending_ = true;
    switchOnOffset_ = 0.0;
    output_ = 0.0;
    primed_ = false;
    bumplessPending_ = false;
    limited_ = false;
}

void AxisController::enable(double currentOutput) {
    reset();
    output_ = std::isfinite(currentOutput) ? currentOutput : 0.0;
    bumplessPending_ = true;
}

double AxisController::hold() {
    // The measurement may jump while it is not trusted: re-prime the filter on return so the
    // derivative does not kick. The integrator keeps its value.
    output_ = 0.0;
    primed_ = false;
    pendingS_ = 0.0;
    limited_ = false;
    lastIntegration_ = 0.0;
    return output_;
}

double AxisController::update(double setpoint, double measurement, double dt) {
    if (!std::isfinite(setpoint) || !std::isfinite(measurement)) {
        ++rejectedInputs_;
        return hold();
    }
    if (!std::isfinite(dt) || dt <= 0.0) return output_;
    if (computePeriodS_ > 0.0) {
        pendingS_ += dt;
        // The first update after a (re)start computes at once; later ones wait for a full period.
        if (primed_ && pendingS_ < computePeriodS_ - 1e-9) return output_;
        dt = primed_ ? pendingS_ : computePeriodS_;
        pendingS_ = 0.0;
    }
    return compute(setpoint, measurement, dt);
}

void AxisController::rejectLastIntegration() {
    // Only what pushes further into the limit; integration back out of it stays.
    if (lastIntegration_ * output_ > 0.0) integral_ -= lastIntegration_;
    lastIntegration_ = 0.0;
}

void AxisController::handOverToFeedForward(double feedForward) {
    if (!std::isfinite(feedForward) || integral_ * feedForward <= 0.0) return;
    integral_ -= std::copysign(std::min(std::abs(integral_), std::abs(feedForward)), feedForward);
}

double AxisController::compute(double setpoint, double measurement, double dt) {
    const PidGains& g = gains_;
    double reference = setpoint;
    if (g.ki > 0.0 && g.kp > 0.0 && g.setpointWeight < 1.0) {
        if (!referencePrimed_) {
            referenceLowPass_ = setpoint;
            referencePrimed_ = true;
        }
        const double ti = g.kp / g.ki;
        referenceLowPass_ += (setpoint - referenceLowPass_) * dt / (ti + dt);
        const double b = std::max(g.setpointWeight, 0.0);
        reference = b * setpoint + (1.0 - b) * referenceLowPass_;
    }
    const double error = reference - measurement;
    // The error at switch-on (a target picked off centre, turned, nearer) is removed by the
    // proportional term at its own pace, exp(-kp t) on an integrating axis. The integrator sees
    // only the departure from that pace, so it gathers nothing on the way and gives nothing
    // back after it: on the whole offset it had overshot a 56 degree yaw offset by 12 %, and
    // needed seconds to give back what it had gathered. A disturbance (a moving, a turning
    // target) departs from the pace and is integrated as before.
    if (switchOnPending_) {
        switchOnOffset_ = switchOnToProportional_ && g.kp > 0.0 ? -error : 0.0;
        switchOnPending_ = false;
    } else {
        switchOnOffset_ *= std::exp(-std::max(g.kp, 0.0) * dt);
    }
    const double integrated = error + switchOnOffset_;

    double derivative = 0.0;
    if (!primed_) {
        filtered_ = measurement;
        primed_ = true;
    } else {
        const double previous = filtered_;
        const double alpha = dt / (std::max(g.derivativeFilterS, 0.0) + dt);
        filtered_ += alpha * (measurement - filtered_);
        derivative = (filtered_ - previous) / dt;
    }

    const double p = g.kp * error;
    const double d = -g.kd * derivative;

    if (bumplessPending_) {
        // Choose the integrator so that this output equals the one the axis already had.
        integral_ = output_ - p - d - g.ki * integrated * dt;
        bumplessPending_ = false;
    } else if (g.ki == 0.0) {
        integral_ *= std::exp(-dt / kBumplessBleedS);
    }

    const double candidate = integral_ + g.ki * integrated * dt;
    const double unlimited = p + candidate + d;
    double limitedOutput = unlimited;
    if (g.outputLimit > 0.0)
        limitedOutput = std::clamp(limitedOutput, -g.outputLimit, g.outputLimit);
    if (g.rateLimit > 0.0) {
        const double step = g.rateLimit * dt;
        limitedOutput = std::clamp(limitedOutput, output_ - step, output_ + step);
    }
    limited_ = limitedOutput != unlimited;

    // Conditional integration: integrate unless the output is limited and the error pushes the
    // same way as the excess.
    const double excess = unlimited - limitedOutput;
    const double before = integral_;
    if (!limited_ || excess * integrated < 0.0) integral_ = candidate;
    if (g.outputLimit > 0.0) integral_ = std::clamp(integral_, -g.outputLimit, g.outputLimit);
    lastIntegration_ = integral_ - before;

    output_ = limitedOutput;
    return output_;
}

}  // namespace vgr
