// Runs the relay auto-tune on the TestPlant's x axis (and the rotation axes), prints the relay
// results, the proposed gains as a profile, and the 70 mm x step of every profile.
#include "core/control/RelayAutotuner.h"

#include "ClosedLoop.h"

#include <cstdio>
#include <numbers>

using namespace vgr;
using namespace vgr::test;

namespace {

RelayAutotuneResult tuneOnPlant(Axis axis, const RelayAutotuneConfig& config) {
    const Pose target = poseFromXyzRpy(0.0, 0.0, 0.0, std::numbers::pi, 0.0, 0.0);
    TestPlant plant(PlantConfig{}, poseFromXyzRpy(0.0, 0.0, 300.0, std::numbers::pi, 0.0, 0.0),
                    [target](double) { return target; });
    PoseServo servo(GainProfile{}, ServoOptions{});
    Vector6d sp = Vector6d::Zero();
    sp[2] = 300.0;
    servo.setSetpoints(sp);
    SafetyLimiter limiter;
    ClosedLoop loop(plant, servo, limiter);
    loop.run(0.2);
    RelayAutotuner tuner(config);
    servo.setAxisOverride(axis, 0.0);
    loop.tick();
    tuner.start(servo.loopSetpoint(axis));
    while (!tuner.done()) {
        servo.setAxisOverride(axis, tuner.update(servo.loopMeasurement(axis), loop.periodS()));
        loop.tick();
    }
    return tuner.result();
}

}  // namespace

int main() {
    RelayAutotuneConfig linear;
    RelayAutotuneConfig angular;
    angular.relayAmplitude = 0.1;
    angular.hysteresis = 0.002;
    angular.maxExcursion = 0.3;
    GainProfile proposed;
    proposed.name = "default";
    proposed.rateHz = 100.0;
    for (Axis a : kAllAxes) {
        const RelayAutotuneResult r = tuneOnPlant(a, isLinear(a) ? linear : angular);
        if (!r.ok) {
            std::printf("%s: %s\n", axisName(a).data(), r.message.c_str());
            return 1;
        }
        std::printf(
            "%-5s relay a %.4f, period %.3f s -> model K %.3f, theta %.4f s, T %.4f s; Ku %.2f, Tu "
            "%.3f s\n",
            axisName(a).data(), r.relayAmplitudeOfCycle, r.relayPeriodS, r.model.gain,
            r.model.deadTimeS, r.model.lagS, r.ultimateGain, r.ultimatePeriodS);
        proposed[a] = r.proposed;
        const auto predicted =
            computeStepMetrics(predictStep(r.proposed, r.model, 1.0, 5.0), 0.0, 1.0);
        std::printf("      predicted step: rise %.3f s, overshoot %.2f %%, settling %.3f s\n",
                    predicted.riseTimeS, predicted.overshootPct, predicted.settlingTimeS);
    }
    std::printf("%s\n", gainProfileToJson(proposed).c_str());
    for (const auto& [label, profile] : {std::pair{"proposed", proposed},
                                         {"default", loadBuiltinGainProfile("default").value()},
                                         {"paper", loadBuiltinGainProfile("paper").value()}}) {
        for (bool compensated : {false, true}) {
            const StepMetrics m = runStepOnPlant(
                profile, {.feedForward = compensated, .latencyCompensation = compensated}, Axis::X,
                70.0, label == std::string("paper") ? 12.0 : 4.0);
            std::printf(
                "%-8s %-12s x 70 mm: rise %.3f s, overshoot %.2f %%, settling %.3f s, sse %.3f, "
                "IAE %.2f\n",
                label, compensated ? "compensated" : "plain", m.riseTimeS, m.overshootPct,
                m.settlingTimeS, m.steadyStateError, m.iae);
        }
    }
    return 0;
}
