// The fault matrix: the driver against the virtual controller over loopback UDP with each fault
// of the fault-injecting path. Per fault: no crash, every answer within the limits, exactly one
// answer per message that arrived, no motion from a stale command, and for faults that break
// the link its detection (against the newest message's age, on the driver's clock) and its
// recovery (guided again with the first command after an immediate operator start). One ctest test
// per row (`test_egm_faults faultMatrix:ROW`).

#include <QtTest>

#include "LoopbackRig.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace vgr;
using namespace vgr::egm;
using namespace vgr::egm::test;

namespace {

void sleepS(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return -1.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

// Watches the driver every millisecond, as an operator would watch the window: sees the link
// go and come back, starts again at once when it is back, and checks that the state never
// shows a stranger's pose. Its figures are on the driver's clock and counters, so that its own
// lateness on a loaded machine is not taken for the driver's.
class LinkWatcher {
  public:
    explicit LinkWatcher(LoopbackRig& rig) : rig_(rig), thread_([this] { run(); }) {}
    ~LinkWatcher() { stop(); }
    // Ends the watch. The figures below are the watching thread's own until then: read them
    // only after stop() (the join makes its writes visible; a vector read while the thread
    // appends to it may be reallocated under the reader).
    void stop() {
        quit_ = true;
        if (thread_.joinable()) thread_.join();
    }
    // Detection: the oldest newest-message a healthy state was read with (the read began that
    // long after the message), and for each loss the youngest it was declared at (the read
    // ended that long after the last message). A driver judging the 50 ms timeout exactly has
    // the first below 50 ms and the second above it, at any load.
    double oldestHealthyMs = 0.0;
    std::vector<double> lossDeclaredAfterMs;
    // Recovery: per return of the link, when the operator started again and, when guidance was
    // first seen, the answers sent until then without a command, and the time.
    struct Recovery {
        double startedS;
        double guidedSeenS = -1.0;
        std::uint64_t unguidedAnswers = 0;
    };
    std::vector<Recovery> recoveries;
    double worstStateOffsetMm = 0.0;  // state vs the controller's own pose

  private:
    void run() {
        double lastArrival = -1.0;
        bool healthy = false;
        bool awaitingGuidance = false;
        std::uint64_t guidedAtStart = 0;
        while (!quit_) {
            const double before = steadyS();
            const RobotState s = rig_.driver().state();
            const double now = steadyS();
            const auto k = rig_.driver().counters();
            if (s.linkHealthy) {
                oldestHealthyMs = std::max(oldestHealthyMs, 1000.0 * (before - s.timestampS));
                const Pose truth = rig_.controller().snapshot().pose;
                worstStateOffsetMm = std::max(
                    worstStateOffsetMm, (s.toolInBase.translation() - truth.translation()).norm());
            }
            if (healthy && !s.linkHealthy)
                lossDeclaredAfterMs.push_back(1000.0 * (now - lastArrival));
            if (!healthy && s.linkHealthy && lastArrival >= 0.0) {
                guidedAtStart = k.guided;
                recoveries.push_back({steadyS()});
                rig_.driver().setEnabled(true);  // the operator starts again at once
                awaitingGuidance = true;
            }
            if (awaitingGuidance && k.guided > guidedAtStart) {
                recoveries.back().guidedSeenS = now;
                recoveries.back().unguidedAnswers = k.answered - k.guided;
                awaitingGuidance = false;
            }
            healthy = s.linkHealthy;
            if (s.linkHealthy) lastArrival = s.timestampS;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    }
    LoopbackRig& rig_;
    std::atomic<bool> quit_{false};
    std::thread thread_;
};

}  // namespace

class EgmFaultTest : public QObject {
    Q_OBJECT
  private slots:
    void faultMatrix_data() {
        QTest::addColumn<QString>("faults");        // both directions (FaultSettings text)
        QTest::addColumn<QString>("toSensorOnly");  // controller -> sensor only
        QTest::addColumn<double>("strangerRate");
        QTest::addColumn<bool>("controllerPause");  // stops 2 s, back with new seqnos
        QTest::addColumn<bool>("breaksLink");
        QTest::newRow("clean") << ""
                               << "" << 0.0 << false << false;
        QTest::newRow("loss1") << "loss=0.01"
                               << "" << 0.0 << false << false;
        QTest::newRow("loss10") << "loss=0.10"
                                << "" << 0.0 << false << false;
        QTest::newRow("loss30") << "loss=0.30"
                                << "" << 0.0 << false << false;
        QTest::newRow("burst100ms") << ""
                                    << "burst-every=1,burst=0.1" << 0.0 << false << true;
        QTest::newRow("delay20ms") << "delay=0.005,jitter=0.015"
                                   << "" << 0.0 << false << false;
        QTest::newRow("duplicates") << "dup=0.2"
                                    << "" << 0.0 << false << false;
        QTest::newRow("reorder") << "reorder=0.2"
                                 << "" << 0.0 << false << false;
        QTest::newRow("truncated") << ""
                                   << "truncate=0.3" << 0.0 << false << false;
        QTest::newRow("bitflip") << ""
                                 << "flip=0.3" << 0.0 << false << false;
        QTest::newRow("oversized") << ""
                                   << "oversize=0.2" << 0.0 << false << false;
        QTest::newRow("wrongfields") << ""
                                     << "fields=0.3" << 0.0 << false << false;
        QTest::newRow("stranger") << ""
                                  << "" << 0.5 << false << false;
        QTest::newRow("controller2s") << ""
                                      << "" << 0.0 << true << true;
    }

    void faultMatrix() {
        QFETCH(QString, faults);
        QFETCH(QString, toSensorOnly);
        QFETCH(double, strangerRate);
        QFETCH(bool, controllerPause);
        QFETCH(bool, breaksLink);
        RigOptions o;
        std::string error;
        QVERIFY2(parseFaultSettings(faults.toStdString(), o.toController, error), error.c_str());
        QVERIFY2(parseFaultSettings((faults + "," + toSensorOnly).toStdString(), o.toSensor, error),
                 error.c_str());
        o.strangerRate = strangerRate;
        o.seed = static_cast<std::uint64_t>(qHash(QString(QTest::currentDataTag())));
        LoopbackRig rig(o);
        QVERIFY(rig.waitFor([&] { return rig.driver().state().linkHealthy; }, 2.0) >= 0.0);

        LinkWatcher watcher(rig);
        rig.startCommanding();
        // Tracking error while the link is up: the arm against the target of 36 ms before.
        double sum2 = 0.0;
        int n = 0;
        const double runS = controllerPause ? 3.5 : 2.5;
        const double t0 = steadyS();
        bool paused = false, resumed = false;
        while (steadyS() - t0 < runS) {
            const double t = steadyS() - t0;
            if (controllerPause && !paused && t >= 0.5) {
                rig.controller().setSending(false);
                paused = true;
            }
            if (controllerPause && paused && !resumed && t >= 2.5) {
                rig.controller().setSending(true);
                resumed = true;
            }
            sleepS(0.01);
            const RobotState s = rig.driver().state();
            if (t > 0.3 && s.linkHealthy && s.enabled) {
                const double e =
                    (s.toolInBase.translation() - rig.targetAt(s.timestampS - 0.036).translation())
                        .norm();
                sum2 += e * e;
                ++n;
            }
        }
        const double stoppedS = steadyS();
        rig.stopCommanding();
        // No motion from a stale command: 0.3 s after the last one the arm stands.
        sleepS(0.3);
        const Pose a = rig.controller().snapshot().pose;
        sleepS(0.5);
        const Pose b = rig.controller().snapshot().pose;
        const double staleMotionMm = (a.translation() - b.translation()).norm();

        watcher.stop();  // before its figures are read
        const auto c = rig.driver().counters();
        const auto v = rig.controller().snapshot();
        const auto lat = rig.driver().replyLatenciesMs();
        const double rms = n > 0 ? std::sqrt(sum2 / n) : -1.0;
        const double detectionMs = watcher.lossDeclaredAfterMs.empty()
                                       ? -1.0
                                       : *std::min_element(watcher.lossDeclaredAfterMs.begin(),
                                                           watcher.lossDeclaredAfterMs.end());
        // Each recovery against the first command accepted after a message of the new guidance
        // was taken (a command stamped before guidance began is refused by design: it never
        // moves the arm): the answers sent since without a command, and the time from the start
        // to guidance seen (the command thread's 10 ms period, its scheduling, one message).
        const auto accepted = rig.acceptedSends();
        std::uint64_t worstUnguidedAfterCommand = 0;
        double recoveryMs = -1.0;
        int recovered = 0;
        int returns = 0;  // of the link while commands still came
        for (const auto& r : watcher.recoveries) {
            if (r.startedS > stoppedS - 0.05) continue;
            ++returns;
            if (r.guidedSeenS < 0.0) continue;
            const auto first = std::find_if(accepted.begin(), accepted.end(), [&](const auto& a) {
                return a.newestArrivalS > r.startedS;
            });
            if (first == accepted.end() || first->sentS > r.guidedSeenS) continue;
            ++recovered;
            worstUnguidedAfterCommand =
                std::max(worstUnguidedAfterCommand, r.unguidedAnswers - first->unguidedAnswers);
            recoveryMs = std::max(recoveryMs, 1000.0 * (r.guidedSeenS - r.startedS));
        }
        qInfo(
            "| %-12s | sent %4llu | answered %4llu | dup %3llu late %3llu | bad %3llu | "
            "stranger %3llu | outside limits %llu | stale motion %.4f mm | losses %llu | "
            "detect %.1f ms | recover max %.1f ms | reply p50 %.3f p99 %.3f ms | "
            "tracking rms %.2f mm | resyncs %llu |",
            QTest::currentDataTag(), static_cast<unsigned long long>(v.sent),
            static_cast<unsigned long long>(c.answered),
            static_cast<unsigned long long>(c.duplicates), static_cast<unsigned long long>(c.late),
            static_cast<unsigned long long>(c.malformed + c.oversized),
            static_cast<unsigned long long>(c.strangers),
            static_cast<unsigned long long>(v.outsideLimits), staleMotionMm,
            static_cast<unsigned long long>(c.linkLosses), detectionMs, recoveryMs,
            percentile(lat, 0.5), percentile(lat, 0.99), rms,
            static_cast<unsigned long long>(c.resyncs));

        QCOMPARE(v.outsideLimits, std::uint64_t{0});
        QCOMPARE(v.whileNotGuidable, std::uint64_t{0});
        QCOMPARE(v.invalid, std::uint64_t{0});  // every answer decodes
        QVERIFY2(staleMotionMm < 0.01, qPrintable(QString("%1 mm").arg(staleMotionMm)));
        // Never more than one answer per message. A flipped bit that leaves a valid message
        // with a new seqno cannot be told from the controller's own: it is answered too.
        if (QString(QTest::currentDataTag()) != "bitflip")
            QVERIFY(c.answered <= v.sent);
        else
            QVERIFY(c.answered <= v.sent + v.sent / 50);
        QVERIFY(c.guided > 0);
        QVERIFY2(watcher.worstStateOffsetMm < 20.0,
                 qPrintable(QString("state %1 mm off the arm").arg(watcher.worstStateOffsetMm)));
        if (breaksLink) {
            QVERIFY(c.linkLosses >= 1);
            QVERIFY(!watcher.lossDeclaredAfterMs.empty());
            // The link is lost once the newest message is 50 ms old: never shown healthy past
            // that, never declared lost before it (measured 49.7-49.9 and 50.1-51 ms idle).
            QVERIFY2(watcher.oldestHealthyMs <= 50.0,
                     qPrintable(QString("healthy %1 ms after the newest message")
                                    .arg(watcher.oldestHealthyMs)));
            QVERIFY2(
                detectionMs > 50.0,
                qPrintable(QString("link lost %1 ms after the newest message").arg(detectionMs)));
            // Guidance resumes with the first command after the start: at most one answer (one
            // in flight while the command was handed over) goes out without it.
            QVERIFY2(recovered == returns && recovered >= 1,
                     qPrintable(QString("%1 of %2 returns of the link guided again")
                                    .arg(recovered)
                                    .arg(returns)));
            QVERIFY2(worstUnguidedAfterCommand <= 1,
                     qPrintable(QString("%1 answers without the command after it was accepted")
                                    .arg(worstUnguidedAfterCommand)));
            qInfo(
                "recovery: %d returns, at most %llu answers unguided after the first command, "
                "%.1f ms from the start to guidance seen",
                recovered, static_cast<unsigned long long>(worstUnguidedAfterCommand), recoveryMs);
        } else {
            QCOMPARE(c.linkLosses, std::uint64_t{0});
        }
        const QString tag = QTest::currentDataTag();
        if (tag == "duplicates") QVERIFY(c.duplicates > 0);
        if (tag == "reorder") QVERIFY(c.late > 0);
        if (tag == "truncated" || tag == "bitflip" || tag == "wrongfields")
            QVERIFY(c.malformed > 0);
        if (tag == "oversized") QVERIFY(c.oversized > 0);
        if (tag == "stranger") QVERIFY(c.strangers > 0 && c.strangers == v.strangerSent);
        if (tag == "controller2s") QVERIFY(c.sessions == 2);
    }
};

QTEST_APPLESS_MAIN(EgmFaultTest)
#include "test_egm_faults.moc"
