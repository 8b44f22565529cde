// Relay auto-tune on plants whose ultimate gain and period are known.
#include "core/control/PlantModel.h"
#include "core/control/RelayAutotuner.h"

#include <QtTest>

#include <cmath>
#include <deque>
#include <numbers>

using namespace vgr;

namespace {

// G = K e^(-theta s) / (s (T s + 1)), stepped at 1 ms; the tuner ticks every `tickS`.
RelayAutotuneResult runRelay(double gain, double theta, double lag,
                             const RelayAutotuneConfig& config, double tickS = 0.001,
                             double* progressSeen = nullptr) {
    constexpr double dt = 0.001;
    RelayAutotuner tuner(config);
    tuner.start(0.0);
    std::deque<double> delay(static_cast<std::size_t>(std::lround(theta / dt)), 0.0);
    double lagged = 0.0, y = 0.0, u = 0.0, untilTick = 0.0;
    for (int i = 0; i < 60000 && !tuner.done(); ++i) {
        if ((untilTick -= dt) <= 1e-12) {
            u = tuner.update(y, tickS);
            untilTick += tickS;
            if (progressSeen && !tuner.done())
                *progressSeen = std::max(*progressSeen, tuner.progress());
        }
        delay.push_back(u);
        const double delayed = delay.front();
        delay.pop_front();
        lagged += lag > 0.0 ? (delayed - lagged) * dt / (lag + dt) : delayed - lagged;
        y += gain * lagged * dt;
    }
    return tuner.result();
}

}  // namespace

class TestRelayAutotune : public QObject {
    Q_OBJECT
  private slots:
    void ultimatePointOfTheModelInClosedForm() {
        // Integrator + dead time: -90 - w theta = -180 at w = pi / (2 theta); Ku = w / K.
        const UltimatePoint u = ultimatePoint({2.0, 0.1, 0.0});
        QVERIFY(u.found);
        QVERIFY(std::abs(u.periodS - 0.4) < 1e-9);
        QVERIFY(std::abs(u.gain - std::numbers::pi / 0.2 / 2.0) < 1e-9);
        QVERIFY(!ultimatePoint({1.0, 0.0, 0.05}).found);
    }

    void findsKuAndTuOfIntegratorWithDeadTime() {
        RelayAutotuneConfig c;
        c.relayAmplitude = 20.0;
        c.hysteresis = 0.3;
        double progress = 0.0;
        const RelayAutotuneResult r = runRelay(1.0, 0.1, 0.0, c, 0.001, &progress);
        QVERIFY2(r.ok, r.message.c_str());
        const double kuTrue = std::numbers::pi / (2.0 * 0.1), tuTrue = 0.4;
        QVERIFY2(std::abs(r.ultimateGain / kuTrue - 1.0) < 0.10,
                 qPrintable(QString("Ku %1, true %2").arg(r.ultimateGain).arg(kuTrue)));
        QVERIFY2(std::abs(r.ultimatePeriodS / tuTrue - 1.0) < 0.10,
                 qPrintable(QString("Tu %1, true %2").arg(r.ultimatePeriodS).arg(tuTrue)));
        QVERIFY(std::abs(r.model.deadTimeS - 0.1) < 0.015);
        QVERIFY(progress > 0.5 && progress < 1.0);  // rose while running; 1 only when done
    }

    void findsKuAndTuWithALagAtTheControlRate() {
        // Dead time 60 ms and a 40 ms lag, tuned from 100 Hz ticks (the ZOH adds ~5 ms).
        RelayAutotuneConfig c;
        const RelayAutotuneResult r = runRelay(1.0, 0.06, 0.04, c, 0.01);
        QVERIFY2(r.ok, r.message.c_str());
        const UltimatePoint truth = ultimatePoint({1.0, 0.065, 0.04});
        QVERIFY2(std::abs(r.ultimateGain / truth.gain - 1.0) < 0.10,
                 qPrintable(QString("Ku %1, true %2; theta %3, T %4, |G| %5, arg %6, period %7")
                                .arg(r.ultimateGain)
                                .arg(truth.gain)
                                .arg(r.model.deadTimeS)
                                .arg(r.model.lagS)
                                .arg(std::abs(r.response))
                                .arg(std::arg(r.response))
                                .arg(r.relayPeriodS)));
        QVERIFY2(std::abs(r.ultimatePeriodS / truth.periodS - 1.0) < 0.10,
                 qPrintable(QString("Tu %1, true %2").arg(r.ultimatePeriodS).arg(truth.periodS)));
    }

    void proposedGainsGiveLowOvershootOnTheModel() {
        for (const IntegratingPlantModel& m :
             {IntegratingPlantModel{1.0, 0.08, 0.0}, IntegratingPlantModel{1.0, 0.06, 0.04},
              IntegratingPlantModel{1.0, 0.2, 0.1}}) {
            const PidGains g = proposeGains(m, RelayAutotuneConfig{});
            const auto samples = predictStep(g, m, 70.0, 6.0, 100.0);
            const StepMetrics s = computeStepMetrics(samples, 0.0, 70.0);
            QVERIFY(s.valid && s.settled);
            QVERIFY2(
                s.overshootPct <= 5.0,
                qPrintable(
                    QString("overshoot %1 % for theta %2").arg(s.overshootPct).arg(m.deadTimeS)));
        }
    }

    void failsWithAMessageWhenNothingOscillates() {
        RelayAutotuneConfig c;
        c.timeoutS = 3.0;
        const RelayAutotuneResult dead = runRelay(0.0, 0.05, 0.0, c);  // the axis does not move
        QVERIFY(!dead.ok);
        QVERIFY2(dead.message.find("no steady oscillation") != std::string::npos,
                 dead.message.c_str());
        const RelayAutotuneResult wrongSign = runRelay(-1.0, 0.05, 0.0, c);
        QVERIFY(!wrongSign.ok);
        QVERIFY2(wrongSign.message.find("excursion") != std::string::npos,
                 wrongSign.message.c_str());
        RelayAutotuner bad(RelayAutotuneConfig{.relayAmplitude = 0.0});
        bad.start(0.0);
        QVERIFY(bad.done() && !bad.result().ok);
    }
};

QTEST_GUILESS_MAIN(TestRelayAutotune)
#include "test_control_relay_autotune.moc"
