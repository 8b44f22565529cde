// The loops close and settle on the TestPlant; the shipped profiles meet (default) or show
// (paper) what they promise for the 70 mm step on x of the paper's Figure 8. The default profile
// is tuned on the full simulated cell (control_tune), so this plant is an independent check.
#include <QtTest>

#include "ClosedLoop.h"

#include <cmath>
#include <numbers>

using namespace vgr;
using namespace vgr::test;

namespace {

QString describe(const StepMetrics& m) {
    return QString("rise %1 s, overshoot %2 %, settling %3 s, steady-state error %4, IAE %5")
        .arg(m.riseTimeS, 0, 'f', 3)
        .arg(m.overshootPct, 0, 'f', 2)
        .arg(m.settlingTimeS, 0, 'f', 3)
        .arg(m.steadyStateError, 0, 'f', 3)
        .arg(m.iae, 0, 'f', 2);
}

}  // namespace

class TestClosedLoopStep : public QObject {
    Q_OBJECT
  private slots:
    void defaultProfileMeetsTheStepTarget_data() {
        QTest::addColumn<bool>("compensated");
        QTest::newRow("plain PID") << false;
        QTest::newRow("latency compensation") << true;
    }
    void defaultProfileMeetsTheStepTarget() {
        QFETCH(bool, compensated);
        const GainProfile gains = loadBuiltinGainProfile("default").value();
        for (double amplitude : {70.0, -70.0}) {
            const StepMetrics m = runStepOnPlant(gains, {.latencyCompensation = compensated},
                                                 Axis::X, amplitude, 4.0);
            qInfo("default, %s, step %+.0f mm on x: %s", compensated ? "compensated" : "plain",
                  amplitude, qPrintable(describe(m)));
            // The step target is overshoot <= 5 %, rise <= 0.8 s, settling <= 1.5 s. The profile,
            // tuned on the full simulated cell, not on this plant, meets it here with room;
            // the bounds sit near what it reaches (deterministic: plain 0.414 s, 1.27 %,
            // 0.742 s, 0.031 mm; compensated 0.621 s, 1.58 %, 1.046 s, 0.089 mm).
            QVERIFY(m.valid && m.settled);
            QVERIFY(m.overshootPct <= 2.5);
            QVERIFY(m.riseTimeS <= (compensated ? 0.70 : 0.50));
            QVERIFY(m.settlingTimeS <= (compensated ? 1.25 : 0.90));
            QVERIFY(m.steadyStateError < (compensated ? 0.15 : 0.06));
        }
    }

    void otherAxesSettle() {
        const GainProfile gains = loadBuiltinGainProfile("default").value();
        const struct {
            Axis axis;
            double amplitude;
            double tolerance;
        } cases[] = {{Axis::Y, 40.0, 0.5},
                     {Axis::Z, 50.0, 0.5},
                     {Axis::Yaw, 0.3, 0.005},
                     {Axis::Roll, 0.1, 0.005}};
        for (const auto& c : cases) {
            const StepMetrics m = runStepOnPlant(gains, {}, c.axis, c.amplitude, 4.0);
            qInfo("default, step %.2f on %s: %s", c.amplitude, axisName(c.axis).data(),
                  qPrintable(describe(m)));
            // Measured: overshoot 1.2-1.44 %, settling 0.99-1.05 s (yaw 1.50 s, its identified
            // dead time is 100 ms against the others' 65-72 ms).
            QVERIFY(m.valid && m.settled);
            QVERIFY(m.overshootPct <= 2.5);
            QVERIFY(m.settlingTimeS <= (c.axis == Axis::Yaw ? 1.8 : 1.3));
            QVERIFY(m.steadyStateError < c.tolerance);
        }
    }

    void paperProfileIsSlow() {
        const GainProfile gains = loadBuiltinGainProfile("paper").value();
        const StepMetrics m = runStepOnPlant(
            gains, {.feedForward = false, .latencyCompensation = false}, Axis::X, 70.0, 12.0);
        qInfo("paper, plain PID, step 70 mm on x: %s", qPrintable(describe(m)));
        QVERIFY(m.valid);
        // The paper's Figure 8: rise about 3 s; 3.04 s here. Its 18 % overshoot is not
        // reproduced: 2.4 % here (its rig's dynamics beyond the gains are not known).
        QVERIFY(m.riseTimeS > 2.7 && m.riseTimeS < 3.4);
        QVERIFY(m.overshootPct < 4.0);
    }
};

QTEST_GUILESS_MAIN(TestClosedLoopStep)
#include "test_control_closed_loop_step.moc"
