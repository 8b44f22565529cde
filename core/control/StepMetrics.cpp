#include "core/control/StepMetrics.h"

#include <algorithm>
#include <cmath>

namespace vgr {
namespace {

// Time at which the normalised response first reaches `level`, interpolated between samples.
bool firstCrossing(const std::vector<ResponseSample>& s, double initial, double step, double level,
                   double& timeS) {
    double prev = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double r = (s[i].measured - initial) / step;
        if (r >= level) {
            if (i == 0 || r == prev) {
                timeS = s[i].timeS;
            } else {
                const double f = (level - prev) / (r - prev);
                timeS = s[i - 1].timeS + f * (s[i].timeS - s[i - 1].timeS);
            }
            return true;
        }
        prev = r;
    }
    return false;
}

}  // namespace

StepMetrics computeStepMetrics(const std::vector<ResponseSample>& samples, double initial,
                               double finalSetpoint) {
    StepMetrics m;
    const double step = finalSetpoint - initial;
    if (samples.size() < 2 || !std::isfinite(step) || std::abs(step) < 1e-12) return m;
    for (const ResponseSample& s : samples)
        if (!std::isfinite(s.timeS) || !std::isfinite(s.measured) || !std::isfinite(s.setpoint))
            return m;

    double t10 = 0.0, t90 = 0.0;
    const bool has10 = firstCrossing(samples, initial, step, 0.1, t10);
    const bool has90 = firstCrossing(samples, initial, step, 0.9, t90);
    m.valid = has10 && has90;
    if (m.valid) m.riseTimeS = t90 - t10;

    double peak = 0.0;
    for (const ResponseSample& s : samples) peak = std::max(peak, (s.measured - initial) / step);
    m.overshootPct = std::max(0.0, peak - 1.0) * 100.0;

    // Settling: the last moment the response is outside the 2 % band, interpolated to the band
    // edge.
    const double band = 0.02 * std::abs(step);
    m.settled = std::abs(samples.back().measured - finalSetpoint) <= band;
    m.settlingTimeS = 0.0;
    for (std::size_t i = samples.size(); i-- > 0;) {
        const double err = std::abs(samples[i].measured - finalSetpoint);
        if (err > band) {
            if (i + 1 < samples.size()) {
                const double next = std::abs(samples[i + 1].measured - finalSetpoint);
                const double f = (err - band) / std::max(err - next, 1e-12);
                m.settlingTimeS = samples[i].timeS + std::clamp(f, 0.0, 1.0) *
                                                         (samples[i + 1].timeS - samples[i].timeS);
            } else {
                m.settlingTimeS = samples[i].timeS;
            }
            break;
        }
    }

    const double endS = samples.back().timeS;
    const double tailStartS = endS - 0.1 * (endS - samples.front().timeS);
    double sum = 0.0;
    int count = 0;
    for (const ResponseSample& s : samples) {
        if (s.timeS >= tailStartS) {
            sum += std::abs(s.setpoint - s.measured);
            ++count;
        }
    }
    m.steadyStateError = count > 0 ? sum / count : 0.0;

    for (std::size_t i = 1; i < samples.size(); ++i) {
        const double e0 = std::abs(samples[i - 1].setpoint - samples[i - 1].measured);
        const double e1 = std::abs(samples[i].setpoint - samples[i].measured);
        m.iae += 0.5 * (e0 + e1) * (samples[i].timeS - samples[i - 1].timeS);
    }
    return m;
}

}  // namespace vgr
