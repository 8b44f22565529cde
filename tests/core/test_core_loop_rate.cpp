// LoopRateMeter: the control loop rate the status bar shows. The loop is paced by absolute
// deadlines (next += period), so after a stall it runs the overdue ticks back to back; the
// rate must stay the number of ticks per second, from the start, through such bursts.
#include "core/runtime/RunStatistics.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

using namespace vgr;

namespace {

// Tick times of a loop with period `periodS` paced by absolute deadlines: tick k starts at its
// deadline k * period, or when the previous tick's work ends if that is later.
std::vector<double> deadlinePacedTicks(double periodS, double durationS,
                                       const std::function<double(int)>& workS) {
    std::vector<double> ticks;
    double busyUntil = 0.0;
    for (int k = 0; k * periodS < durationS; ++k) {
        const double t = std::max(k * periodS, busyUntil);
        ticks.push_back(t);
        busyUntil = t + workS(k);
    }
    return ticks;
}

// The smoothing of 1/dt that the status bar used to show (alpha 0.05, from 0).
double smoothedInverseDtPeak(const std::vector<double>& ticks) {
    double rate = 0.0, peak = 0.0;
    for (std::size_t i = 1; i < ticks.size(); ++i) {
        const double dt = ticks[i] - ticks[i - 1];
        rate = 0.95 * rate + 0.05 * (dt > 0 ? 1.0 / dt : 0.0);
        peak = std::max(peak, rate);
    }
    return peak;
}

}  // namespace

class TestLoopRate : public QObject {
    Q_OBJECT
  private slots:
    void regularLoopIsItsNominalRateFromTheSecondTick() {
        LoopRateMeter meter;
        QCOMPARE(meter.rateHz(), 0.0);
        meter.tick(0.0);
        QCOMPARE(meter.rateHz(), 0.0);  // one tick is no rate yet
        for (int k = 1; k <= 300; ++k) {
            meter.tick(k * 0.01);
            QVERIFY2(std::abs(meter.rateHz() - 100.0) < 1e-6,
                     qPrintable(QString("tick %1: %2 Hz").arg(k).arg(meter.rateHz())));
        }
        QVERIFY(meter.periodStdDevMs() < 1e-6);
        QVERIFY(meter.ticksInWindow() <= 101);  // only the last second is kept
    }

    void startUpStallAndCatchUpBurstStillGive100Hz() {
        // The first tick takes 45 ms (first robot state, cold caches); the four overdue ticks
        // then run back to back, 20 us apart; later ticks take 0.2 ms.
        const auto ticks =
            deadlinePacedTicks(0.01, 3.0, [](int k) { return k == 0 ? 0.045 : 2e-4; });
        QVERIFY(ticks[4] - ticks[1] < 0.001);  // the burst is there
        // What the status bar showed: the smoothed 1/dt shoots far past 100 Hz on the burst.
        const double smoothedPeak = smoothedInverseDtPeak(ticks);
        qInfo("smoothed 1/dt peaks at %.0f Hz on the start-up burst", smoothedPeak);
        QVERIFY(smoothedPeak > 150.0);

        // The windowed rate is 100 Hz from 0.1 s on, except while the burst leaves the window
        // (about 1.0 s to 1.05 s): the second that holds the four catch-up ticks really ran
        // up to 104 ticks, so up to 4 Hz more shows for those 50 ms.
        LoopRateMeter meter;
        double worstSteady = 0.0, worstAtTheEdge = 0.0;
        for (double t : ticks) {
            meter.tick(t);
            const double error = std::abs(meter.rateHz() - 100.0);
            if (t >= 0.1 && (t < 1.0 || t >= 1.06)) worstSteady = std::max(worstSteady, error);
            if (t >= 1.0 && t < 1.06) worstAtTheEdge = std::max(worstAtTheEdge, error);
        }
        qInfo(
            "windowed rate: within %.3f Hz of 100 Hz from 0.1 s on, %.2f Hz while the burst "
            "leaves the window",
            worstSteady, worstAtTheEdge);
        QVERIFY(worstSteady < 0.5);
        QVERIFY(worstAtTheEdge <= 4.0 * 1.0001);
        QVERIFY(std::abs(meter.rateHz() - 100.0) < 1e-6);
    }

    void aStallLaterInTheRunKeepsTheRateAndShowsAsJitter() {
        // At 2 s one tick takes 30 ms: three ticks are overdue and run back to back.
        const auto ticks =
            deadlinePacedTicks(0.01, 3.0, [](int k) { return k == 200 ? 0.03 : 2e-4; });
        LoopRateMeter meter;
        double worst = 0.0, jitterAfter = 0.0;
        for (double t : ticks) {
            meter.tick(t);
            if (t >= 1.0) worst = std::max(worst, std::abs(meter.rateHz() - 100.0));
            if (t > 2.05 && t < 2.5) jitterAfter = std::max(jitterAfter, meter.periodStdDevMs());
        }
        qInfo("rate within %.3f Hz of 100 Hz around a 30 ms stall; period std dev %.2f ms", worst,
              jitterAfter);
        // At most the two bunched ticks per second more, as they leave the window.
        QVERIFY(worst <= 2.0 * 1.0001);
        // Periods of 30 ms and ~0 ms among 10 ms ones: the spread shows, about 2.4 ms here.
        QVERIFY(jitterAfter > 2.0 && jitterAfter < 5.0);
    }

    void aSlowLoopShowsItsRealRate() {
        LoopRateMeter meter;
        for (int k = 0; k < 200; ++k) meter.tick(k * 0.0125);  // 80 Hz
        QVERIFY(std::abs(meter.rateHz() - 80.0) < 1e-6);
        LoopRateMeter egm;
        for (int k = 0; k < 1000; ++k) egm.tick(k * 0.004);  // EGM: 250 Hz
        QVERIFY(std::abs(egm.rateHz() - 250.0) < 1e-6);
    }

    void aSmallBufferStillMeasuresTheRate() {
        LoopRateMeter meter(1.0, 16);  // fewer slots than ticks in a second
        for (int k = 0; k < 500; ++k) meter.tick(k * 0.01);
        QCOMPARE(meter.ticksInWindow(), std::size_t(16));
        QVERIFY(std::abs(meter.rateHz() - 100.0) < 1e-6);
    }

    void badTimesRestartOrAreIgnored() {
        LoopRateMeter meter;
        for (int k = 0; k < 50; ++k) meter.tick(k * 0.01);
        meter.tick(std::nan(""));
        QVERIFY(std::abs(meter.rateHz() - 100.0) < 1e-6);
        meter.tick(0.2);  // the clock went backwards (another cell): start again
        QCOMPARE(meter.ticksInWindow(), std::size_t(1));
        QCOMPARE(meter.rateHz(), 0.0);
        meter.tick(0.2);  // two ticks at one instant span no time: no rate, not infinity
        QCOMPARE(meter.rateHz(), 0.0);
        LoopRateMeter odd(-1.0, 0);  // a bad window falls back to 1 s
        odd.tick(0.0);
        odd.tick(0.5);
        QCOMPARE(odd.rateHz(), 2.0);
    }
};

QTEST_GUILESS_MAIN(TestLoopRate)
#include "test_core_loop_rate.moc"
