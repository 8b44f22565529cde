#include "OperatorMonkey.h"

#include "app/CellConfiguration.h"
#include "app/CellFile.h"
#include "core/control/PidGains.h"
#include "core/runtime/CellLoop.h"
#include "drivers/sim/SimCell.h"

#include "SessionInvariants.h"

#include <cmath>
#include <limits>
#include <memory>
#include <random>

namespace vgr::test {

namespace {

// The operator's cell: drivers, configuration and the runtime, as app/CellSession composes
// them, but with the simulated cell in lockstep and the robot port watched by the invariants.
struct MonkeyCell {
    std::unique_ptr<sim::SimCell> cell;
    std::shared_ptr<Robot> robot;
    std::shared_ptr<Camera> camera;
    app::CellConfiguration config;
    std::unique_ptr<SessionInvariants> invariants;
    std::unique_ptr<CellLoop> runtime;  // the session's wiring, as the runtime's threads run it
    std::uint64_t frameSeen = 0;
    bool robotConnected = true;
    double lastFreshStateS = 0.0;
    double newestFrameS = 0.0;
    std::size_t frames = 0;
    std::shared_ptr<const Frame> oldFrame;  // kept for feeding stale frames
};

std::string buildCell(MonkeyCell& m, const std::string& sceneName, std::uint64_t seed) {
    auto scene = sim::loadScene(sceneName);
    if (!scene) return scene.error();
    m.cell = std::make_unique<sim::SimCell>(scene.value(), seed);
    m.robot = m.cell->robot();
    m.camera = m.cell->camera();
    const app::CellFile cellFile = app::cellFromDriverUri("sim:" + sceneName);
    auto config = app::makeCellConfiguration(app::AppOptions{}, cellFile, m.robot->capabilities());
    if (!config) return config.error();
    m.config = config.value();
    if (Status s = m.robot->connect(); !s) return s.message();
    if (Status s = m.robot->setEnabled(true); !s) return s.message();
    if (Status s = m.camera->start(); !s) return s.message();
    m.invariants =
        std::make_unique<SessionInvariants>(m.config.limits, 1.0 / m.config.control.rateHz);

    RobotPort port;
    sim::SimCell* cell = m.cell.get();
    port.clock = [cell] { return cell->now(); };
    port.state = [&m] { return m.robot->state(); };
    port.send = [&m](const RobotCommand& c) {
        m.invariants->commandSent(c);
        return m.robot->send(c);
    };
    port.stopNow = [&m] { m.robot->stopNow(); };
    port.enable = [&m] { return m.robot->setEnabled(true); };
    RuntimeSettings settings;
    settings.perception = m.config.perception;
    settings.control = m.config.control;
    settings.limits = m.config.limits;
    settings.gains = m.config.gains;
    settings.startTrackingOnSelect = true;
    settings.snapshotRateHz = 10.0 * m.config.control.rateHz;  // a snapshot after every tick
    m.runtime =
        std::make_unique<CellLoop>(m.camera->frames(), m.camera->intrinsics(), port, settings);
    return {};
}

// One control period of the cell and the session, then the invariants.
void tick(MonkeyCell& m) {
    const double periodS = 1.0 / m.config.control.rateHz;
    const double now = m.cell->now() + periodS;
    const auto delivered = m.cell->advanceTo(now);
    m.frames += delivered.size();
    if (!delivered.empty()) {
        m.newestFrameS = delivered.back()->timestampS;
        if (!m.oldFrame || delivered.back()->timestampS - m.oldFrame->timestampS > 2.0)
            m.oldFrame = delivered.back();
    }
    const RobotState state = m.robot->state();
    if (m.robotConnected && state.linkHealthy) m.lastFreshStateS = state.timestampS;
    // The tracker's turn on the newest frame, if new, then the control tick: what the
    // runtime's two threads do, in a fixed order.
    const auto [frame, version] = m.camera->frames().latestWithVersion();
    if (frame && version != m.frameSeen) {
        m.frameSeen = version;
        m.runtime->processFrame(*frame);
    }
    m.runtime->controlTick(m.runtime->sampleRobot());
    const auto snapshot = m.runtime->snapshot();
    m.invariants->tickEnded(now, *snapshot, now - state.timestampS, now - m.newestFrameS);
}

GainProfile scaled(GainProfile g, double factor) {
    for (Axis a : kAllAxes) {
        g[a].kp *= factor;
        g[a].ki *= factor;
        g[a].kd *= factor;
    }
    g.name += " x" + std::to_string(factor);
    return g;
}

}  // namespace

MonkeyRun runOperatorMonkey(const std::string& scene, std::uint64_t seed, int actions) {
    MonkeyRun run;
    run.scene = scene;
    run.seed = seed;
    MonkeyCell m;
    if (std::string e = buildCell(m, scene, seed); !e.empty()) {
        run.setupError = e;
        return run;
    }
    std::mt19937_64 rng(seed);
    auto uniform = [&](double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(rng);
    };
    auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    const Intrinsics in = m.camera->intrinsics();
    auto anyPixel = [&] {
        // A fifth of the clicks land off the image: the view's margins, a second screen.
        return cv::Point2i(integer(-in.width / 4, in.width + in.width / 4),
                           integer(-in.height / 4, in.height + in.height / 4));
    };
    auto targetPixel = [&]() -> cv::Point2i {
        const sim::CellTruth truth = m.cell->truthAt(m.cell->now());
        const std::string name = m.cell->scene().defaults.trackTarget;
        if (const sim::ObjectTruth* t = truth.find(name))
            if (auto px = m.cell->project(t->poseInBase.translation()))
                return {static_cast<int>(std::lround(px->x())),
                        static_cast<int>(std::lround(px->y()))};
        return anyPixel();
    };
    const GainProfile defaults = m.config.gains;
    for (int i = 0; i < 20; ++i) tick(m);  // the first frames

    auto runTicks = [&](int ticks) {
        for (int t = 0; t < ticks; ++t) {
            tick(m);
            ++run.modesSeen[toString(m.runtime->snapshot()->mode)];
        }
    };
    for (int a = 0; a < actions; ++a) {
        const int choice = integer(0, 99);
        std::string name;
        int ticks = integer(1, 6);               // an operator's next click comes this soon...
        const int motionTicks = integer(5, 40);  // ...or, after a start, when the motion has run
        OperatorSession& session = *m.runtime;
        if (choice < 20) {
            name = "click target";
            session.selectTarget(targetPixel());
            m.invariants->operatorStarted();
            ticks = motionTicks;
        } else if (choice < 28) {
            name = "click anywhere";
            session.selectTarget(anyPixel());
            m.invariants->operatorStarted();
        } else if (choice < 32) {
            name = "start";
            session.startTracking();
            m.invariants->operatorStarted();
            ticks = motionTicks;
        } else if (choice < 39) {
            name = "stop";
            session.stop();
            m.invariants->operatorStopped(m.cell->now());
        } else if (choice < 46) {
            name = "contour";
            ContourPoints points{anyPixel(), anyPixel(), integer(0, 4) != 0};
            session.setContourPoints(points);
            if (integer(0, 1) == 1) {
                session.startContour();
                m.invariants->operatorStarted();
                ticks = motionTicks;
            }
        } else if (choice < 56) {
            name = "step test";
            const Axis axis = kAllAxes[static_cast<std::size_t>(integer(0, 5))];
            const bool linear = axis == Axis::X || axis == Axis::Y || axis == Axis::Z;
            // Mostly what an operator would ask, sometimes far past the workspace; either sign.
            const double scale = integer(0, 4) == 0 ? 10.0 : 1.0;
            const double amplitude = (integer(0, 1) ? 1.0 : -1.0) * scale *
                                     (linear ? uniform(1.0, 40.0) : uniform(0.01, 0.15));
            session.startStepTest(axis, amplitude, uniform(0.2, 4.0));
            m.invariants->operatorStarted();
            ticks = motionTicks;
        } else if (choice < 61) {
            name = "auto-tune";
            session.startAutotune(kAllAxes[static_cast<std::size_t>(integer(0, 5))]);
            m.invariants->operatorStarted();
            ticks = motionTicks;
        } else if (choice < 68) {
            name = "gains";
            switch (integer(0, 4)) {
                case 0:
                    session.setGains(defaults);
                    break;
                case 1:
                    session.setGains(scaled(defaults, 50.0));
                    break;  // extreme
                case 2:
                    session.setGains(scaled(defaults, 0.0));
                    break;  // all zero
                case 3: {
                    // A corrupt file never becomes gains: the panel shows the reader's message.
                    std::string text = gainProfileToJson(defaults);
                    text[static_cast<std::size_t>(integer(0, static_cast<int>(text.size()) - 1))] =
                        '#';
                    if (auto p = parseGainProfile(text, "monkey.json"); p)
                        session.setGains(p.value());
                    break;
                }
                default: {
                    // What no reader lets through, straight at the session: the loops must not
                    // turn it into a NaN command.
                    GainProfile bad = defaults;
                    bad[kAllAxes[static_cast<std::size_t>(integer(0, 5))]].kp =
                        std::numeric_limits<double>::quiet_NaN();
                    session.setGains(bad);
                }
            }
        } else if (choice < 73) {
            // The robot's link drops for a while, then comes back (the operator must press
            // Start again to move).
            name = "robot disconnect";
            m.robot->disconnect();
            m.robotConnected = false;
            runTicks(integer(2, 60));
            if (m.robot->connect()) m.robotConnected = true;
        } else if (choice < 78) {
            name = "camera disconnect";
            m.camera->stop();
            runTicks(integer(2, 60));
            m.camera->start();
        } else if (choice < 83) {
            // A camera stuck on an old buffer: the same old frame, again and again.
            name = "stale frames";
            m.camera->stop();
            const int stuck = integer(2, 60);
            for (int t = 0; t < stuck && m.oldFrame; ++t) {
                m.camera->frames().publish(m.oldFrame);
                runTicks(1);
            }
            m.camera->start();
        } else {
            name = "wait";
            ticks = integer(5, 30);
        }
        ++run.actionCounts[name];
        runTicks(ticks);
        ++run.actions;
    }
    run.simulatedS = m.cell->now();
    run.commands = m.invariants->commandsChecked();
    run.frames = m.frames;
    run.violations = m.invariants->violations();
    return run;
}

}  // namespace vgr::test
