#include "core/control/RelayAutotuner.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vgr {

IntegratingPlantModel identifyFromFrequencyPoint(std::complex<double> response, double omega,
                                                 double plantGain) {
    IntegratingPlantModel m;
    m.gain = plantGain;
    const double magnitude = std::abs(response);
    double phase = std::arg(response);
    if (phase > 0.0) phase -= 2.0 * std::numbers::pi;  // a lagging point: keep it in (-2 pi, 0]
    // |G| = K / (w sqrt(1 + w^2 T^2)): a magnitude below K / w is the lag's doing.
    const double ratio = plantGain / (omega * magnitude);
    if (ratio > 1.0) {
        m.lagS = std::sqrt(ratio * ratio - 1.0) / omega;
    } else {
        m.lagS = 0.0;
        m.gain = omega * magnitude;  // the cycle says the gain is higher than assumed
    }
    // arg G = -pi/2 - atan(w T) - w theta.
    m.deadTimeS =
        std::max(0.0, (-std::numbers::pi / 2 - phase - std::atan(omega * m.lagS)) / omega);
    return m;
}

PidGains proposeGains(const IntegratingPlantModel& m, const RelayAutotuneConfig& c) {
    PidGains g;
    const double theta = std::max(m.deadTimeS + m.lagS, 1e-3);
    const double tauC = std::max(c.lambda, 0.1) * theta;
    const double ti = 4.0 * (tauC + theta);
    g.kp = 1.0 / (m.gain * (tauC + theta));
    g.ki = g.kp / ti;
    g.kd = 0.0;
    g.setpointWeight = std::clamp(c.setpointWeight, 0.0, 1.0);
    g.derivativeFilterS = c.minDerivativeFilterS;
    g.outputLimit = c.outputLimit;
    g.rateLimit = c.rateLimit;
    return g;
}

void RelayAutotuner::start(double setpoint) {
    setpoint_ = setpoint;
    output_ = 0.0;
    elapsedS_ = 0.0;
    lastRiseS_ = -1.0;
    cycles_ = 0;
    measured_ = 0;
    sumPeriod_ = sumAmplitude_ = 0.0;
    previousPeriodS_ = 0.0;
    harmonicY_ = harmonicU_ = sumResponse_ = {};
    running_ = true;
    done_ = false;
    result_ = RelayAutotuneResult{};
    if (!(config_.relayAmplitude > 0.0) || !(config_.hysteresis >= 0.0) ||
        !(config_.timeoutS > 0.0) || config_.cyclesToMeasure < 1 || config_.cyclesToSkip < 0 ||
        !std::isfinite(setpoint))
        fail(
            "relay auto-tune: invalid configuration (relay amplitude and timeout must be > 0, "
            "hysteresis >= 0, at least one cycle to measure, finite set point)");
}

void RelayAutotuner::fail(std::string message) {
    running_ = false;
    done_ = true;
    output_ = 0.0;
    result_.ok = false;
    result_.message = std::move(message);
}

double RelayAutotuner::progress() const {
    if (done_) return 1.0;
    const int total = config_.cyclesToSkip + config_.cyclesToMeasure;
    return std::clamp(static_cast<double>(cycles_) / total, 0.0, 0.99);
}

double RelayAutotuner::update(double measurement, double dt) {
    if (!running_) return 0.0;
    if (!std::isfinite(measurement) || !std::isfinite(dt) || dt <= 0.0) {
        fail("relay auto-tune: the measurement or the tick length was not finite");
        return 0.0;
    }
    elapsedS_ += dt;
    const double error = setpoint_ - measurement;
    if (std::abs(error) > config_.maxExcursion) {
        fail("relay auto-tune: the axis left the allowed excursion (" +
             std::to_string(config_.maxExcursion) +
             "): check the loop sign, or lower the relay amplitude");
        return 0.0;
    }
    if (elapsedS_ > config_.timeoutS) {
        fail("relay auto-tune: no steady oscillation within " + std::to_string(config_.timeoutS) +
             " s (" + std::to_string(cycles_) +
             " cycles): check that the axis moves and its "
             "measurement is trusted, or raise the relay amplitude above the hysteresis");
        return 0.0;
    }
    if (output_ == 0.0) {
        output_ = error >= 0.0 ? config_.relayAmplitude : -config_.relayAmplitude;
        cycleMax_ = cycleMin_ = measurement;
    }
    cycleMax_ = std::max(cycleMax_, measurement);
    cycleMin_ = std::min(cycleMin_, measurement);
    if (previousPeriodS_ > 0.0) {
        // First harmonics over this cycle, at the frequency of the cycle before (steady by now).
        // The measurement is sampled now; the output was applied over the last tick and is
        // dated at its start, so the tick's zero-order hold (dt / 2) counts as plant delay, as
        // a loop at this rate will see it.
        const double w = 2.0 * std::numbers::pi / previousPeriodS_;
        const double sinceRise = elapsedS_ - lastRiseS_;
        harmonicY_ += (measurement - setpoint_) * std::polar(dt, -w * sinceRise);
        harmonicU_ += output_ * std::polar(dt, -w * (sinceRise - dt));
    }
    if (output_ < 0.0 && error > config_.hysteresis) {
        output_ = config_.relayAmplitude;
        // A cycle runs from one switch to +d to the next.
        if (lastRiseS_ >= 0.0) {
            ++cycles_;
            const double period = elapsedS_ - lastRiseS_;
            if (cycles_ > config_.cyclesToSkip && previousPeriodS_ > 0.0 &&
                std::abs(harmonicU_) > 0.0) {
                sumPeriod_ += period;
                sumAmplitude_ += 0.5 * (cycleMax_ - cycleMin_);
                sumResponse_ += harmonicY_ / harmonicU_;
                ++measured_;
            }
            previousPeriodS_ = period;
            harmonicY_ = harmonicU_ = {};
            cycleMax_ = cycleMin_ = measurement;
        }
        lastRiseS_ = elapsedS_;
        if (measured_ >= config_.cyclesToMeasure) finish();
    } else if (output_ > 0.0 && error < -config_.hysteresis) {
        output_ = -config_.relayAmplitude;
    }
    return running_ ? output_ : 0.0;
}

void RelayAutotuner::finish() {
    running_ = false;
    done_ = true;
    const double a = sumAmplitude_ / measured_;
    const double period = sumPeriod_ / measured_;
    result_.relayAmplitudeOfCycle = a;
    result_.relayPeriodS = period;
    if (!(a > config_.hysteresis) || !(period > 0.0)) {
        result_.ok = false;
        result_.message =
            "relay auto-tune: the oscillation is no larger than the hysteresis band: "
            "lower the hysteresis or raise the relay amplitude";
        output_ = 0.0;
        return;
    }
    result_.response = sumResponse_ / static_cast<double>(measured_);
    result_.model = identifyFromFrequencyPoint(result_.response, 2.0 * std::numbers::pi / period,
                                               config_.plantGain);
    const UltimatePoint u = ultimatePoint(result_.model);
    if (!u.found) {
        result_.ok = false;
        result_.message =
            "relay auto-tune: the identified plant has no dead time, so no ultimate point";
        output_ = 0.0;
        return;
    }
    result_.ultimateGain = u.gain;
    result_.ultimatePeriodS = u.periodS;
    result_.proposed = proposeGains(result_.model, config_);
    result_.ok = true;
    output_ = 0.0;
}

}  // namespace vgr
