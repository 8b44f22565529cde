// The EGM driver against the virtual controller over real loopback UDP: one answer per message
// (the median within 1 ms), guidance that starts from the feedback and follows the command, the
// controller's states (motors off, EGM stopped, RAPID stopped, convergence stop), a lost link
// reported within its timeout and nothing moving after it until the operator starts again.

#include <QtTest>

#include "LoopbackRig.h"

#include <algorithm>
#include <cmath>

using namespace vgr;
using namespace vgr::egm;
using namespace vgr::egm::test;

namespace {

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return -1.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

double distance(const Pose& a, const Pose& b) { return (a.translation() - b.translation()).norm(); }

void sleepS(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

}  // namespace

class EgmLoopbackTest : public QObject {
    Q_OBJECT
  private slots:
    void answersEveryMessageOnceMedianWithinOneMillisecond() {
        LoopbackRig rig;
        QVERIFY(rig.waitFor([&] { return rig.driver().state().linkHealthy; }, 2.0) >= 0.0);
        rig.startCommanding();
        sleepS(2.0);
        rig.stopCommanding();
        sleepS(0.05);
        const auto c = rig.driver().counters();
        const auto v = rig.controller().snapshot();
        const auto lat = rig.driver().replyLatenciesMs();
        const double p50 = percentile(lat, 0.5), p99 = percentile(lat, 0.99);
        const auto link = rig.driver().linkStatus();
        qInfo(
            "sent %llu, answered %llu (guided %llu), reply p50 %.3f ms p99 %.3f ms, rate %.1f Hz,"
            " jitter %.3f ms",
            static_cast<unsigned long long>(v.sent), static_cast<unsigned long long>(c.answered),
            static_cast<unsigned long long>(c.guided), p50, p99, link.messageRateHz.value_or(-1),
            link.intervalJitterMs.value_or(-1));
        // Exactly one answer to each message (the last may still be in flight).
        QVERIFY(c.answered + 1 >= v.sent && c.answered <= v.sent);
        QCOMPARE(c.duplicates + c.malformed + c.strangers, std::uint64_t{0});
        // The median answer is well within the 1 ms: 0.2 ms measured. The tail depends on what
        // else the machine runs (p99 0.3 ms idle, 1.9 ms on a loaded CI machine), so it is a
        // benchmark figure (vgr-egm-bench, against a bare echo), not a test threshold.
        QVERIFY2(p50 < 0.5, qPrintable(QString("reply p50 %1 ms").arg(p50)));
        QVERIFY(p99 >= p50);
        // 250 Hz: a loaded machine may stretch the controller's sleeps a little.
        QVERIFY(link.messageRateHz && *link.messageRateHz > 200.0 && *link.messageRateHz < 260.0);
        QCOMPARE(v.outsideLimits, std::uint64_t{0});
        QVERIFY(c.guided > v.sent / 2);
    }

    void followsTheCommandFromTheFeedbackPose() {
        LoopbackRig rig;
        QVERIFY(rig.waitFor([&] { return rig.driver().state().linkHealthy; }, 2.0) >= 0.0);
        const Pose start = rig.driver().state().toolInBase;
        QVERIFY(distance(start, rig.startPose()) < 1e-6);
        rig.startCommanding();
        // Track for 1 s, then compare with the target of 36 ms earlier (the arm's latency, 30 ms,
        // plus about the wait for the next answer; measured 0.2 mm at up to 157 mm/s).
        double worst = 0.0;
        for (int i = 0; i < 100; ++i) {
            sleepS(0.01);
            if (i < 30) continue;
            const auto s = rig.driver().state();
            worst = std::max(worst, distance(s.toolInBase, rig.targetAt(s.timestampS - 0.036)));
        }
        qInfo("worst distance from the target 36 ms earlier: %.2f mm", worst);
        QVERIFY2(worst < 1.0, qPrintable(QString("%1 mm").arg(worst)));
        QCOMPARE(rig.controller().snapshot().outsideLimits, std::uint64_t{0});
    }

    void staleCommandHoldsTheArm() {
        LoopbackRig rig;
        QVERIFY(rig.waitFor([&] { return rig.driver().state().linkHealthy; }, 2.0) >= 0.0);
        rig.startCommanding();
        sleepS(0.6);  // moving at about 150 mm/s
        rig.stopCommanding();
        // The command goes stale after 100 ms; the arm stops within its latency and braking.
        sleepS(0.3);
        const Pose a = rig.controller().snapshot().pose;
        sleepS(0.7);
        const Pose b = rig.controller().snapshot().pose;
        qInfo("travel from 0.3 s to 1.0 s after the last command: %.4f mm", distance(a, b));
        QVERIFY(distance(a, b) < 0.01);
    }

    void controllerStatesStopGuidanceUntilTheOperatorStarts_data() {
        QTest::addColumn<QString>("state");
        QTest::newRow("motors off") << "motors";
        QTest::newRow("EGM stopped") << "egm";
        QTest::newRow("RAPID stopped") << "rapid";
    }
    void controllerStatesStopGuidanceUntilTheOperatorStarts() {
        QFETCH(QString, state);
        LoopbackRig rig;
        auto set = [&](bool on) {
            if (state == "motors") rig.controller().setMotorsOn(on);
            if (state == "egm") rig.controller().setEgmRunning(on);
            if (state == "rapid") rig.controller().setRapidRunning(on);
        };
        QVERIFY(rig.waitFor([&] { return rig.driver().state().linkHealthy; }, 2.0) >= 0.0);
        rig.startCommanding();
        sleepS(0.5);
        set(false);
        const double seen =
            rig.waitFor([&] { return rig.driver().state().mode == RobotMode::Fault; }, 1.0);
        QVERIFY(seen >= 0.0);
        QVERIFY(!rig.driver().state().enabled);
        sleepS(0.3);
        const Pose before = rig.controller().snapshot().pose;
        set(true);  // the controller is back; the command thread still sends
        sleepS(0.5);
        const auto v = rig.controller().snapshot();
        qInfo("%s: seen in %.1f ms; moved %.4f mm in 0.5 s after it came back, before a start",
              qPrintable(state), 1000.0 * seen, distance(before, v.pose));
        QVERIFY(distance(before, v.pose) < 0.01);
        QCOMPARE(v.whileNotGuidable, std::uint64_t{0});
        // The operator starts again: it moves.
        QVERIFY(rig.driver().setEnabled(true).ok());
        sleepS(0.4);
        QVERIFY(distance(before, rig.controller().snapshot().pose) > 5.0);
    }

    void convergenceStopEndsGuidance() {
        RigOptions o;
        o.convergenceMm = 0.5;
        o.convergenceRad = 0.01;
        o.condTimeS = 0.2;
        LoopbackRig rig(o);
        QVERIFY(rig.waitFor([&] { return rig.driver().state().linkHealthy; }, 2.0) >= 0.0);
        // A constant target (the start pose): the arm is within the band at once.
        RobotCommand c;
        c.targetToolInBase = rig.startPose();
        for (int i = 0; i < 50 && !rig.controller().snapshot().convergenceMet; ++i) {
            c.timestampS = steadyS();
            rig.driver().send(c);
            sleepS(0.01);
        }
        const auto v = rig.controller().snapshot();
        QVERIFY(v.convergenceMet);
        QVERIFY(rig.waitFor([&] { return rig.driver().state().mode == RobotMode::Fault; }, 0.5) >=
                0.0);
        QCOMPARE(std::string(rig.driver().linkStatus().motion), std::string("stopped"));
    }

    void lostLinkIsReportedInTimeAndNothingMovesUntilAStart() {
        LoopbackRig rig;
        QVERIFY(rig.waitFor([&] { return rig.driver().state().linkHealthy; }, 2.0) >= 0.0);
        rig.startCommanding();
        sleepS(0.5);
        rig.controller().setSending(false);
        // The driver's own clock brackets the moment it calls the link lost: the last reading
        // taken before a state that was still healthy, and the first taken after one that was
        // not. Both against the arrival of the newest message (state().timestampS, same clock),
        // so neither this thread's late wake-ups nor the socket's delivery enter the figure.
        double lastHealthyS = -1.0, firstLostS = -1.0, newestArrivalS = -1.0, lostOnControllerS = 0;
        const double giveUpS = steadyS() + 1.0;
        while (steadyS() < giveUpS) {
            const double before = steadyS();
            const RobotState st = rig.driver().state();
            if (!st.linkHealthy) {
                firstLostS = steadyS();
                lostOnControllerS = rig.controller().now();
                break;
            }
            lastHealthyS = before;
            newestArrivalS = st.timestampS;
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        QVERIFY2(firstLostS >= 0.0,
                 "the link was never called lost after the controller went quiet");
        const double stillHealthyMs = 1000.0 * (lastHealthyS - newestArrivalS);
        const double detectionMs =
            1000.0 * (lostOnControllerS - rig.controller().snapshot().lastSentS);
        QCOMPARE(rig.driver().state().mode, RobotMode::Disconnected);
        QVERIFY(!rig.driver().send(RobotCommand{steadyS(), rig.startPose(), {}}).ok());
        sleepS(2.0);
        const Pose before = rig.controller().snapshot().pose;
        rig.controller().setSending(true);
        QVERIFY(rig.waitFor([&] { return rig.driver().state().linkHealthy; }, 1.0) >= 0.0);
        const auto v = rig.controller().snapshot();
        const double recoveryMs = 1000.0 * (rig.controller().now() - v.resumedAtS);
        sleepS(0.5);  // the command thread sends all along
        const double moved = distance(before, rig.controller().snapshot().pose);
        qInfo(
            "link loss seen %.1f ms after the last message was sent (the state was last healthy "
            "%.2f ms after it arrived); link back %.1f ms after the controller resumed; moved "
            "%.4f mm before a start",
            detectionMs, stillHealthyMs, recoveryMs, moved);
        // Declared as soon as the 50 ms have passed, from the age of the newest message, however
        // late the I/O thread wakes: no reading taken more than 50 ms after the newest arrival
        // may show a healthy link. The end-to-end figure above (50.9 ms on an idle machine) also
        // holds this thread's wake-up latency, so it is reported, not asserted.
        QVERIFY2(newestArrivalS > 0.0 && stillHealthyMs <= 50.0,
                 qPrintable(QString("healthy %1 ms after the newest message").arg(stillHealthyMs)));
        QVERIFY2(1000.0 * (firstLostS - newestArrivalS) > 50.0,
                 "the link was called lost before its 50 ms had passed");
        QVERIFY(moved < 0.01);
        QCOMPARE(rig.driver().counters().sessions, std::uint64_t{2});
        QVERIFY(rig.driver().setEnabled(true).ok());
        sleepS(0.4);
        QVERIFY(distance(before, rig.controller().snapshot().pose) > 5.0);
    }

    void linkStatusDescribesTheController() {
        LoopbackRig rig;
        QVERIFY(rig.waitFor([&] { return rig.driver().state().linkHealthy; }, 2.0) >= 0.0);
        sleepS(0.3);
        const RobotLinkStatus l = rig.driver().linkStatus();
        QCOMPARE(l.protocol, std::string("EGM"));
        QVERIFY2(l.peer.rfind("127.0.0.1:", 0) == 0, l.peer.c_str());
        QCOMPARE(l.motors, std::string("on"));
        QCOMPARE(l.motion, std::string("running"));
        QCOMPARE(l.program, std::string("running"));
        // A healthy link: the newest message is younger than the 50 ms link timeout.
        QVERIFY(l.sinceLastMessageMs && *l.sinceLastMessageMs < 50.0);
        QVERIFY(l.replyP99Ms.has_value());
    }
};

QTEST_APPLESS_MAIN(EgmLoopbackTest)
#include "test_egm_loopback.moc"
