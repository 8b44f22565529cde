// How resources/gains/default.json is made: the relay auto-tune of each axis on the full
// simulated cell (scene paper-tracking, lockstep, seed 1), run as the operator runs it from the
// tuning panel: the step target picked in the image, tracked with plain holding gains, then the
// relay on one axis while the others hold. Its plant is the whole loop: the rendered stereo
// pair, perception, the runtime's stages and the simulated arm. It prints each relay result and
// the proposed profile, then the 70 mm x step of the proposed and the built-in profiles on the
// TestPlant, the other plant, which the control tests check the shipped profile on.
//
// The relay and the identification are the runtime's own (ControlStage, RelayAutotuner). The
// tuning rule is RelayAutotuner's SIMC rule with lambda = 2.5 instead of the runtime's 2: on the
// cell lambda = 2 settles a 70 mm x step in 1.58 s (overshoot 2.5 %), over the step target's
// 1.5 s; 2.5 settles it in 1.05-1.07 s (rise 0.66 s, overshoot 1.4-1.5 %), 3 in 1.2 s with a
// 0.77 s rise.
//
// Usage: control_tune [SCENE [LAMBDA]]
#include "core/control/RelayAutotuner.h"
#include "core/runtime/ControlStage.h"
#include "core/runtime/TrackingStage.h"
#include "drivers/RobotLimits.h"
#include "drivers/sim/SimCell.h"

#include "ClosedLoop.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

using namespace vgr;
using namespace vgr::test;

namespace {

// Proportional only, about a third of the tuned loops' speed: holds the axes that are not being
// tuned, and the tuned one before its relay starts, without depending on any tuned profile.
GainProfile holdingGains() {
    GainProfile g;
    g.name = "holding";
    for (Axis a : kAllAxes) g[a].kp = 1.5;
    return g;
}

std::optional<AutotuneRun> tuneOnCell(const sim::Scene& scene, Axis axis, std::string& why) {
    ControlSettings settings;
    settings.robotLatencyS = scene.robot.latencyS;
    sim::SimCell cell(scene, 1);
    auto camera = cell.camera();
    auto robot = cell.robot();
    if (!robot->connect() || !robot->setEnabled(true) || !camera->start()) {
        why = "the simulated cell did not start";
        return std::nullopt;
    }
    PoseHistory cameraPoses;
    TrackingStage tracking(PerceptionConfig{}, cameraPoses);
    // The cell's limits as the application derives them from the arm (drivers/RobotLimits).
    SafetyLimits limits;
    limitsWithinArm(*robot->capabilities(), settings.rateHz, limits);
    ControlStage control(holdingGains(), limits, settings, cameraPoses);
    const std::string target = scene.defaults.stepTarget;
    std::shared_ptr<const TargetObservation> observation;
    bool selected = false, tracking_ = false, tuning = false;
    double trackingSinceS = 0.0;
    {
        const RobotState s = robot->state();
        cameraPoses.push(s.timestampS, s.toolInBase);
    }
    const double tickS = 1.0 / settings.rateHz;
    for (long k = 1; k * tickS < 60.0; ++k) {
        const double now = static_cast<double>(k) * tickS;
        const auto frames = cell.advanceTo(now);
        const RobotState state = robot->state();
        cameraPoses.push(state.timestampS, state.toolInBase);
        for (const auto& frame : frames) {
            if (!selected) {
                const auto truth = cell.truthOfFrame(frame->sequence);
                const sim::ObjectTruth* t = truth ? truth->find(target) : nullptr;
                const auto px = t ? cell.project(t->poseInBase.translation()) : std::nullopt;
                if (!px) {
                    why = "the step target '" + target + "' is not in view";
                    return std::nullopt;
                }
                tracking.requestSelect({static_cast<int>(std::lround(px->x())),
                                        static_cast<int>(std::lround(px->y()))});
                selected = true;
            }
            observation = tracking.process(*frame).observation;
            if (!tracking_ && observation->status == TargetStatus::Locked) {
                control.startTracking(state, now);
                tracking_ = true;
                trackingSinceS = now;
            }
        }
        if (tracking_ && !tuning && now - trackingSinceS >= 1.5) {
            control.startAutotune(axis, state, now);
            tuning = true;
        }
        const ControlOutput out = control.tick(now, state, observation);
        if (out.stopRobot) robot->stopNow();
        if (out.command) robot->send(*out.command);
        control.refreshSnapshots(now);
        if (tuning && control.autotuneRun() && control.autotuneRun()->complete) {
            if (!control.autotuneRun()->message.empty()) {
                why = control.autotuneRun()->message;
                return std::nullopt;
            }
            return *control.autotuneRun();
        }
        if (tracking_ && control.mode() != OperatorMode::Tracking &&
            control.mode() != OperatorMode::AutoTune) {
            why = control.statusText();
            return std::nullopt;
        }
    }
    why = "no result within 60 s: " + control.statusText();
    return std::nullopt;
}

// The identified dead time with the lag folded in, theta' = theta + T, which is all the SIMC
// rule uses: back from the runtime's proposal, kp = 1 / (K (lambda + 1) theta'), K = 1.
IntegratingPlantModel modelOf(const AutotuneRun& run) {
    IntegratingPlantModel m;
    m.gain = 1.0;
    m.deadTimeS = 1.0 / ((RelayAutotuneConfig{}.lambda + 1.0) * run.proposed.kp);
    m.lagS = 0.0;
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string sceneName = argc > 1 ? argv[1] : "paper-tracking";
    RelayAutotuneConfig rule;
    rule.lambda = argc > 2 ? std::atof(argv[2]) : 2.5;
    auto scene = sim::loadScene(sceneName);
    if (!scene.ok()) {
        std::fprintf(stderr, "control_tune: %s\n", scene.error().c_str());
        return 2;
    }
    GainProfile proposed;
    proposed.name = "default";
    proposed.rateHz = 100.0;
    for (Axis a : kAllAxes) {
        std::string why;
        const auto run = tuneOnCell(scene.value(), a, why);
        if (!run) {
            std::printf("%s: %s\n", axisName(a).data(), why.c_str());
            return 1;
        }
        const IntegratingPlantModel model = modelOf(*run);
        rule.outputLimit = run->proposed.outputLimit;
        rule.rateLimit = run->proposed.rateLimit;
        proposed[a] = proposeGains(model, rule);
        std::printf(
            "%-5s on the cell: Ku %.3f, Tu %.3f s, dead time and lag %.4f s; lambda %.2f: kp %.3f, "
            "ki %.3f, b %.2f\n",
            axisName(a).data(), run->ultimateGain, run->ultimatePeriodS, model.deadTimeS,
            rule.lambda, proposed[a].kp, proposed[a].ki, proposed[a].setpointWeight);
        const double amplitude = isLinear(a) ? 70.0 : 0.17;
        const auto m = computeStepMetrics(
            predictStep(proposed[a], model, amplitude, 2.5, proposed.rateHz), 0.0, amplitude);
        std::printf(
            "      predicted step on that model: rise %.3f s, overshoot "
            "%.2f %%, settling %.3f s\n",
            m.riseTimeS, m.overshootPct, m.settlingTimeS);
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
                "TestPlant %-8s %-12s x 70 mm: rise %.3f s, overshoot %.2f %%, settling %.3f s, "
                "sse %.3f, IAE %.2f\n",
                label, compensated ? "compensated" : "plain", m.riseTimeS, m.overshootPct,
                m.settlingTimeS, m.steadyStateError, m.iae);
        }
    }
    return 0;
}
