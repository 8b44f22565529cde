// PID numerics of AxisController against hand-computed values.
#include "core/control/AxisController.h"

#include <QtTest>

#include <cmath>
#include <limits>

using vgr::AxisController;
using vgr::PidGains;

class TestAxisController : public QObject {
    Q_OBJECT
  private slots:
    void proportionalOnly() {
        PidGains g;
        g.kp = 2.5;
        AxisController c(g);
        QCOMPARE(c.update(10.0, 4.0, 0.01), 15.0);
        QCOMPARE(c.update(10.0, 12.0, 0.01), -5.0);
    }

    void integralAccumulatesErrorTimesDt() {
        PidGains g;
        g.ki = 3.0;
        AxisController c(g);
        double u = 0.0;
        for (int i = 0; i < 100; ++i) u = c.update(1.0, 0.0, 0.01);  // 1 s of unit error
        QVERIFY(std::abs(u - 3.0) < 1e-9);
        // Gains are per second: the same second at 10 ms or 50 ms ticks gives the same output.
        AxisController slow(g);
        for (int i = 0; i < 20; ++i) u = slow.update(1.0, 0.0, 0.05);
        QVERIFY(std::abs(u - 3.0) < 1e-9);
    }

    void derivativeActsOnMeasurementOnly() {
        PidGains g;
        g.kp = 1.0;
        g.kd = 0.5;
        g.derivativeFilterS = 0.0;
        AxisController c(g);
        c.update(0.0, 0.0, 0.01);
        // A set-point step: only the proportional part reacts, no derivative kick.
        QCOMPARE(c.update(10.0, 0.0, 0.01), 10.0);
        // The measurement moving up by 1 in 10 ms: D = -kd * 100 = -50.
        const double u = c.update(10.0, 1.0, 0.01);
        QVERIFY(std::abs(u - (9.0 - 50.0)) < 1e-9);
    }

    void derivativeFilterSmoothsAStaircase() {
        PidGains g;
        g.kd = 1.0;
        g.derivativeFilterS = 0.05;
        AxisController c(g);
        c.update(0.0, 0.0, 0.01);
        // A 1-unit measurement jump: unfiltered it would give -100; filtered alpha = 0.01/0.06.
        const double u = c.update(0.0, 1.0, 0.01);
        QVERIFY(std::abs(u - (-1.0 / 0.06)) < 1e-9);
    }

    void outputAndRateLimitsHold() {
        PidGains g;
        g.kp = 100.0;
        g.outputLimit = 50.0;
        g.rateLimit = 1000.0;  // 10 per 10 ms tick
        AxisController c(g);
        double previous = 0.0;
        for (int i = 0; i < 50; ++i) {
            const double u = c.update(i % 7 == 0 ? -1e6 : 1e6, 0.0, 0.01);
            QVERIFY(std::abs(u) <= 50.0 + 1e-12);
            QVERIFY(std::abs(u - previous) <= 10.0 + 1e-9);
            previous = u;
        }
        QVERIFY(c.limited());
    }

    void antiWindupRecoversFast() {
        PidGains g;
        g.kp = 1.0;
        g.ki = 2.0;
        g.outputLimit = 5.0;
        AxisController withLimit(g);
        // 5 s against the limit with a large error: an unguarded integrator would reach 1000.
        for (int i = 0; i < 500; ++i) withLimit.update(100.0, 0.0, 0.01);
        QVERIFY(withLimit.integral() <= 5.0 + 1e-9);
        // Error changes sign: the output must leave the limit at once, not after unwinding.
        const double u = withLimit.update(0.0, 10.0, 0.01);
        QVERIFY2(u < 0.0, qPrintable(QString("output %1 after the error changed sign").arg(u)));
    }

    void bumplessEnable() {
        PidGains g;
        g.kp = 4.0;
        g.ki = 1.0;
        g.kd = 0.2;
        AxisController c(g);
        c.enable(37.5);
        const double first = c.update(10.0, 0.0, 0.01);  // P alone would give 40
        QVERIFY(std::abs(first - 37.5) < 1e-9);
        const double second = c.update(10.0, 0.0, 0.01);
        QVERIFY(std::abs(second - first) < 0.2);  // continues smoothly: +ki e dt
    }

    void bumplessOffsetBleedsWithoutIntegral() {
        PidGains g;
        g.kp = 2.0;
        AxisController c(g);
        c.enable(10.0);
        QVERIFY(std::abs(c.update(0.0, 0.0, 0.01) - 10.0) < 1e-9);
        double u = 0.0;
        for (int i = 0; i < 300; ++i) u = c.update(0.0, 0.0, 0.01);  // 3 s = 6 bleed constants
        QVERIFY(std::abs(u) < 10.0 * std::exp(-5.5));
    }

    void holdFreezesIntegratorAndAvoidsKick() {
        PidGains g;
        g.kp = 1.0;
        g.ki = 1.0;
        g.kd = 1.0;
        g.derivativeFilterS = 0.0;
        AxisController c(g);
        c.update(0.0, 0.0, 0.01);  // switched on without an error: all of the step integrates
        for (int i = 0; i < 100; ++i) c.update(1.0, 0.0, 0.01);
        const double frozen = c.integral();
        QCOMPARE(c.hold(), 0.0);
        QCOMPARE(c.integral(), frozen);
        // The measurement jumped while held: no derivative kick on return.
        const double u = c.update(1.0, 50.0, 0.01);
        QVERIFY(std::abs(u - (1.0 - 50.0 + frozen + 1.0 * (1.0 - 50.0) * 0.01)) < 1e-9);
    }

    // An error present at switch-on is the proportional term's: on an integrating plant the
    // integrator gathers nothing while it decays at the P loop's pace, so there is no overshoot;
    // a constant disturbance after it is still integrated away.
    void anErrorAtSwitchOnIsLeftToTheProportionalTerm() {
        PidGains g;
        g.kp = 3.0;
        g.ki = 3.0;
        AxisController c(g);
        c.setSwitchOnToProportional(true);
        double y = 10.0, overshoot = 0.0;
        const double dt = 0.001;
        for (int i = 0; i < 3000; ++i) {
            y += c.update(0.0, y, dt) * dt;  // the plant integrates the command
            overshoot = std::max(overshoot, -y);
        }
        QVERIFY2(overshoot < 1e-3, qPrintable(QString("overshoot %1").arg(overshoot)));
        QVERIFY(std::abs(y) < 10.0 * std::exp(-8.5));  // 3 s = 9 P time constants
        QVERIFY(std::abs(c.integral()) < 1e-3);
        // A constant drift of the plant (a moving target) afterwards: integrated away.
        for (int i = 0; i < 10000; ++i) y += (c.update(0.0, y, dt) + 1.0) * dt;
        QVERIFY2(std::abs(y) < 0.01, qPrintable(QString("left %1").arg(y)));
        QVERIFY(std::abs(c.integral() + 1.0) < 0.01);
    }

    void setpointWeightActsOnChangesOnly() {
        PidGains g;
        g.kp = 4.0;
        g.ki = 2.0;
        g.setpointWeight = 0.5;
        AxisController c(g);
        // At rest on a large operating point (a 300 mm standoff): no pull toward b r.
        for (int i = 0; i < 100; ++i) QVERIFY(std::abs(c.update(300.0, 300.0, 0.01)) < 1e-9);
        // A 10 mm step: the first output is kp (b dr + (1 - b) dr dt / (Ti + dt)) + ki dr dt.
        const double ti = g.kp / g.ki;
        const double expectedReference = 300.0 + 0.5 * 10.0 + 0.5 * 10.0 * 0.01 / (ti + 0.01);
        const double expected = (expectedReference - 300.0) * (g.kp + g.ki * 0.01);
        QVERIFY(std::abs(c.update(310.0, 300.0, 0.01) - expected) < 1e-9);
    }

    void nonFiniteInputHoldsWithoutNaN() {
        PidGains g;
        g.kp = 1.0;
        g.ki = 1.0;
        AxisController c(g);
        c.update(1.0, 0.0, 0.01);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        QCOMPARE(c.update(1.0, nan, 0.01), 0.0);
        QCOMPARE(c.update(std::numeric_limits<double>::infinity(), 0.0, 0.01), 0.0);
        QVERIFY(std::isfinite(c.update(1.0, 0.0, nan)));
        QVERIFY(std::isfinite(c.update(1.0, 0.0, -1.0)));
        QVERIFY(std::isfinite(c.integral()));
        QCOMPARE(c.rejectedInputs(), 2ul);
    }

    void computeRateMakesASampledLoop() {
        // Per-sample gains 0.2 at 4 Hz, ticked at 100 Hz: the loop computes every 25 ticks and
        // each 0.25 s period moves the axis by exactly 0.2 of the error.
        PidGains g;
        g.kp = 0.2 * 4.0;
        AxisController c(g, 4.0);
        double position = 0.0;
        for (int period = 0; period < 3; ++period) {
            const double before = position;
            for (int tick = 0; tick < 25; ++tick)
                position += c.update(100.0, position, 0.01) * 0.01;
            QVERIFY2(std::abs((position - before) - 0.2 * (100.0 - before)) < 1e-6,
                     qPrintable(QString("period %1 moved %2").arg(period).arg(position - before)));
        }
    }
};

QTEST_GUILESS_MAIN(TestAxisController)
#include "test_control_axis_controller.moc"
