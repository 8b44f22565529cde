// Step metrics on responses whose metrics are known in closed form.
#include "core/control/StepMetrics.h"
#include "core/control/StepTest.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace vgr;

namespace {

std::vector<ResponseSample> sampled(double durationS, double dt, double initial, double final,
                                    double (*shape)(double)) {
    std::vector<ResponseSample> s;
    for (int i = 0; i * dt <= durationS + 1e-12; ++i) {
        const double t = i * dt;
        s.push_back({t, final, initial + (final - initial) * shape(t)});
    }
    return s;
}

constexpr double kTau = 0.4;
double firstOrder(double t) { return 1.0 - std::exp(-t / kTau); }

constexpr double kZeta = 0.5;
constexpr double kOmega = 6.0;
double secondOrder(double t) {
    const double wd = kOmega * std::sqrt(1.0 - kZeta * kZeta);
    const double phi = std::acos(kZeta);
    return 1.0 -
           std::exp(-kZeta * kOmega * t) / std::sqrt(1.0 - kZeta * kZeta) * std::sin(wd * t + phi);
}

}  // namespace

class TestStepMetrics : public QObject {
    Q_OBJECT
  private slots:
    void firstOrderResponse() {
        const auto s = sampled(5.0, 0.001, 10.0, 80.0, firstOrder);
        const StepMetrics m = computeStepMetrics(s, 10.0, 80.0);
        QVERIFY(m.valid);
        QVERIFY(std::abs(m.riseTimeS - kTau * std::log(9.0)) < 0.002);  // 0.879 s
        QVERIFY(m.overshootPct < 1e-9);
        QVERIFY(std::abs(m.settlingTimeS - kTau * std::log(50.0)) < 0.002);  // 1.565 s
        QVERIFY(m.settled);
        QVERIFY(m.steadyStateError < 70.0 * std::exp(-4.5 / kTau) * 1.01);
        QVERIFY(std::abs(m.iae - 70.0 * kTau) < 0.01);  // integral of 70 e^-t/tau
    }

    void secondOrderOvershoot() {
        const auto s = sampled(4.0, 0.001, 0.0, -70.0, secondOrder);  // a downward step
        const StepMetrics m = computeStepMetrics(s, 0.0, -70.0);
        const double expected =
            100.0 * std::exp(-std::numbers::pi * kZeta / std::sqrt(1.0 - kZeta * kZeta));
        QVERIFY2(
            std::abs(m.overshootPct - expected) < 0.05,
            qPrintable(QString("overshoot %1, expected %2").arg(m.overshootPct).arg(expected)));
        // Settling of an underdamped response is about 4 / (zeta omega); the envelope bound is
        // ln(50 / sqrt(1 - zeta^2)) / (zeta omega).
        const double bound = std::log(50.0 / std::sqrt(1.0 - kZeta * kZeta)) / (kZeta * kOmega);
        QVERIFY(m.settlingTimeS <= bound + 0.002);
        QVERIFY(m.settlingTimeS > 0.5 * bound);
    }

    void responseThatNeverRisesIsInvalid() {
        std::vector<ResponseSample> s;
        for (int i = 0; i < 100; ++i) s.push_back({i * 0.01, 70.0, 3.0});
        const StepMetrics m = computeStepMetrics(s, 0.0, 70.0);
        QVERIFY(!m.valid);
        QVERIFY(!m.settled);
        QVERIFY(std::abs(m.steadyStateError - 67.0) < 1e-9);
    }

    void badInputGivesInvalidNotNaN() {
        QVERIFY(!computeStepMetrics({}, 0.0, 1.0).valid);
        std::vector<ResponseSample> s{{0.0, 1.0, 0.0}, {0.1, 1.0, std::nan("")}};
        const StepMetrics m = computeStepMetrics(s, 0.0, 1.0);
        QVERIFY(!m.valid);
        QVERIFY(std::isfinite(m.iae));
        QVERIFY(!computeStepMetrics(s, 1.0, 1.0).valid);  // zero step
    }

    void stepTestRecordsOneAxisStep() {
        StepTest test(Axis::X, 70.0, 2.0, 100.0);
        Vector6d held;
        held << 0.0, 0.0, 300.0, 0.0, 0.0, 0.0;
        test.start(held, 10.0);
        const Vector6d sp = test.setpoints();
        QCOMPARE(sp[0], 70.0);
        QCOMPARE(sp[2], 300.0);  // the others held
        const auto capacity = test.samples().capacity();
        for (int i = 0; i <= 200; ++i) test.record(10.0 + i * 0.01, 70.0 * firstOrder(i * 0.01));
        QCOMPARE(test.samples().capacity(), capacity);  // no reallocation while recording
        QVERIFY(test.finished(12.0));
        const StepMetrics m = test.metrics();
        QVERIFY(m.valid);
        QVERIFY(std::abs(m.riseTimeS - kTau * std::log(9.0)) < 0.01);
    }
};

QTEST_GUILESS_MAIN(TestStepMetrics)
#include "test_control_step_metrics.moc"
