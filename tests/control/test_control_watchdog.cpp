// Staleness watchdog and target-loss policy timing.
#include "core/control/StalenessWatchdog.h"
#include "core/control/TargetLossPolicy.h"

#include <QtTest>

#include <cmath>

using namespace vgr;

class TestWatchdog : public QObject {
    Q_OBJECT
  private slots:
    void staleObservationHoldsThenStops() {
        SafetyLimits l;
        l.observationHoldAgeS = 0.1;
        l.observationStopAgeS = 0.5;
        StalenessWatchdog w(l);
        QCOMPARE(w.evaluate(0.05, 0.01), WatchdogVerdict::Run);
        QCOMPARE(w.evaluate(0.1, 0.01), WatchdogVerdict::Run);  // at the limit is still fresh
        QCOMPARE(w.evaluate(0.11, 0.01), WatchdogVerdict::Hold);
        QCOMPARE(w.cause(), StaleSource::Observation);
        QCOMPARE(w.evaluate(0.05, 0.01), WatchdogVerdict::Run);  // a fresh frame resumes
        QCOMPARE(w.evaluate(0.51, 0.01), WatchdogVerdict::Stop);
        QCOMPARE(w.evaluate(0.01, 0.01), WatchdogVerdict::Stop);  // latched
        w.reset();
        QCOMPARE(w.evaluate(0.01, 0.01), WatchdogVerdict::Run);
    }

    void staleRobotStateAndGarbageAges() {
        SafetyLimits l;
        l.robotStateHoldAgeS = 0.02;
        l.robotStateStopAgeS = 0.2;
        StalenessWatchdog w(l);
        QCOMPARE(w.evaluate(0.0, 0.03), WatchdogVerdict::Hold);
        QCOMPARE(w.cause(), StaleSource::RobotState);
        QCOMPARE(w.evaluate(0.0, std::nan("")), WatchdogVerdict::Stop);
        w.reset();
        QCOMPARE(w.evaluate(-1.0, 0.0), WatchdogVerdict::Stop);  // a negative age is not fresh
        QCOMPARE(w.cause(), StaleSource::Observation);
    }

    void droppedFramesOnlyHoldBriefly() {
        // 30 fps with every other frame dropped: ages up to 67 ms + 40 ms delivery stay Run with
        // the default hold age; a 300 ms gap holds; the loop never stops.
        StalenessWatchdog w;
        int holds = 0;
        for (int tick = 0; tick < 300; ++tick) {
            const double t = tick * 0.01;
            const double lastFrame = (t > 1.0 && t < 1.3) ? 1.0 : std::floor(t * 15.0) / 15.0;
            const WatchdogVerdict v = w.evaluate(t - lastFrame + 0.04, 0.004);
            QVERIFY(v != WatchdogVerdict::Stop);
            holds += v == WatchdogVerdict::Hold;
        }
        QVERIFY2(holds >= 17 && holds <= 20, qPrintable(QString::number(holds)));
    }

    void targetLossHoldsThenStops() {
        TargetLossPolicy p(0.2, 1.0);
        QCOMPARE(p.update(true, 0.0), TargetLossState::Tracking);
        QCOMPARE(p.update(false, 0.1), TargetLossState::Holding);
        QCOMPARE(p.update(false, 0.3), TargetLossState::Holding);  // 0.2 s lost
        QCOMPARE(p.update(false, 0.31), TargetLossState::Lost);
        QCOMPARE(p.update(true, 0.5), TargetLossState::Tracking);  // re-acquired
        QCOMPARE(p.update(false, 1.0), TargetLossState::Holding);
        QCOMPARE(p.update(false, 2.0), TargetLossState::Lost);
        QCOMPARE(p.update(false, 2.01), TargetLossState::Stopped);
        QVERIFY(std::abs(p.lostForS() - 1.01) < 1e-9);
        QCOMPARE(p.update(true, 2.1), TargetLossState::Stopped);  // needs the operator
        p.reset();
        QCOMPARE(p.update(true, 2.2), TargetLossState::Tracking);
    }

    void targetLossConfiguredFromLimits() {
        SafetyLimits l;
        l.targetLossHoldS = 0.05;
        l.targetLossStopAfterS = 0.5;
        TargetLossPolicy p(l);
        p.update(false, 10.0);
        QCOMPARE(p.update(false, 10.06), TargetLossState::Lost);
        QCOMPARE(p.update(false, 10.6), TargetLossState::Stopped);
        TargetLossPolicy odd(1.0, 0.5);  // stop before hold: stop moves to the hold time
        QCOMPARE(odd.stopAfterS(), 1.0);
        TargetLossPolicy clock(0.1, 0.2);
        QCOMPARE(clock.update(true, std::nan("")), TargetLossState::Holding);
    }
};

QTEST_GUILESS_MAIN(TestWatchdog)
#include "test_control_watchdog.moc"
