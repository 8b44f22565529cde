#include "core/control/PlantModel.h"

#include "core/control/AxisController.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vgr {

std::complex<double> frequencyResponse(const IntegratingPlantModel& m, double omega) {
    const std::complex<double> s(0.0, omega);
    return m.gain * std::exp(-m.deadTimeS * s) / (s * (m.lagS * s + 1.0));
}

UltimatePoint ultimatePoint(const IntegratingPlantModel& m) {
    UltimatePoint u;
    if (m.deadTimeS <= 0.0 || m.gain <= 0.0) return u;  // a lag alone never reaches -180 degrees
    // Phase -pi/2 - atan(w T) - w theta falls monotonically: bisect for -pi.
    const auto excessPhase = [&](double w) {
        return std::atan(w * m.lagS) + w * m.deadTimeS - std::numbers::pi / 2;
    };
    double lo = 0.0, hi = std::numbers::pi / (2.0 * m.deadTimeS);  // theta alone reaches it here
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (excessPhase(mid) > 0.0 ? hi : lo) = mid;
    }
    const double w = 0.5 * (lo + hi);
    u.found = true;
    u.gain = 1.0 / std::abs(frequencyResponse(m, w));
    u.periodS = 2.0 * std::numbers::pi / w;
    return u;
}

std::vector<ResponseSample> predictStep(const PidGains& gains, const IntegratingPlantModel& m,
                                        double amplitude, double durationS, double controlRateHz) {
    std::vector<ResponseSample> out;
    if (!std::isfinite(amplitude) || !std::isfinite(durationS) || durationS <= 0.0 ||
        !std::isfinite(controlRateHz) || controlRateHz <= 0.0)
        return out;
    durationS = std::min(durationS, 120.0);
    constexpr double kSimDtS = 0.0005;
    const double controlDt = 1.0 / controlRateHz;
    const int delaySteps = static_cast<int>(std::lround(std::max(m.deadTimeS, 0.0) / kSimDtS));
    std::vector<double> delayLine(static_cast<std::size_t>(delaySteps) + 1, 0.0);
    std::size_t head = 0;

    AxisController loop(gains);
    loop.update(0.0, 0.0, controlDt);  // at rest before the step: primes the set-point filter
    double lagged = 0.0, position = 0.0, command = 0.0, nextControlS = 0.0;
    const int steps = static_cast<int>(durationS / kSimDtS);
    out.reserve(static_cast<std::size_t>(durationS * controlRateHz) + 2);
    for (int i = 0; i <= steps; ++i) {
        const double t = i * kSimDtS;
        if (t + 1e-12 >= nextControlS) {
            command = loop.update(amplitude, position, controlDt);
            out.push_back({t, amplitude, position});
            nextControlS += controlDt;
        }
        delayLine[head] = command;
        head = (head + 1) % delayLine.size();
        const double delayed = delayLine[head];  // written delaySteps steps ago
        lagged +=
            m.lagS > 0.0 ? (delayed - lagged) * kSimDtS / (m.lagS + kSimDtS) : (delayed - lagged);
        position += m.gain * lagged * kSimDtS;
    }
    return out;
}

}  // namespace vgr
