// The loops close and settle on the TestPlant; the shipped profiles meet (default) or show
// (paper) what they promise for the 70 mm step on x of the paper's Figure 8.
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
            QVERIFY(m.valid && m.settled);
            QVERIFY(m.overshootPct <= 5.0);
            QVERIFY(m.riseTimeS <= 0.8);
            QVERIFY(m.settlingTimeS <= 1.5);
            QVERIFY(m.steadyStateError < 0.5);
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
            QVERIFY(m.valid && m.settled);
            QVERIFY(m.overshootPct <= 10.0);
            QVERIFY(m.steadyStateError < c.tolerance);
        }
    }

    void paperProfileIsSlow() {
        const GainProfile gains = loadBuiltinGainProfile("paper").value();
        const StepMetrics m = runStepOnPlant(
            gains, {.feedForward = false, .latencyCompensation = false}, Axis::X, 70.0, 12.0);
        qInfo("paper, plain PID, step 70 mm on x: %s", qPrintable(describe(m)));
        QVERIFY(m.valid);
        // The paper's Figure 8: rise about 3 s.
        QVERIFY(m.riseTimeS > 2.0 && m.riseTimeS < 4.5);
    }
};

QTEST_GUILESS_MAIN(TestClosedLoopStep)
#include "test_control_closed_loop_step.moc"
