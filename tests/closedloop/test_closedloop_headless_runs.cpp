// The headless runner as a user runs it: closed loops on the simulated cell, judged on the JSON
// report it writes against the simulator's ground truth; and bad options refused clearly.

#include <QtTest>

#include "HeadlessRun.h"

namespace {

using Run = vgr::test::HeadlessRun;
using vgr::test::at;

Run runOperator(const QStringList& args, int timeoutMs = 600000) {
    return vgr::test::runHeadless(args, timeoutMs);
}

}  // namespace

class TestHeadlessRuns : public QObject {
    Q_OBJECT
  private slots:
    void stepWithDefaultGainsMeetsItsTargets() {
        const Run r =
            runOperator({"--scenario", "paper-tracking", "--mode", "step", "--duration", "5"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        const QJsonObject step = r.report.value("step").toObject();
        qInfo("default x step 70 mm: rise %.3f s, overshoot %.2f %%, settling %.3f s, sse %.3f mm",
              step["rise_time_s"].toDouble(), step["overshoot_pct"].toDouble(),
              step["settling_time_s"].toDouble(), step["steady_state_error"].toDouble());
        QCOMPARE(step["axis"].toString(), QString("x"));
        QCOMPARE(step["amplitude_mm"].toDouble(), 70.0);
        QVERIFY(step["valid"].toBool());
        // The step target is overshoot <= 5 %, rise <= 0.8 s, settling <= 1.5 s; the bounds sit
        // near what the default gains reach on this cell (seeds 1-3: rise 0.66 s,
        // overshoot 1.4-1.5 %, settling 1.05-1.07 s, steady-state error 0.08-0.28 mm).
        QVERIFY(step["overshoot_pct"].toDouble() <= 3.0);
        QVERIFY(step["rise_time_s"].toDouble() <= 0.75);
        QVERIFY(step["rise_time_s"].toDouble() > 0.5);  // a step the robot really had to make
        QVERIFY(step["settling_time_s"].toDouble() <= 1.3);
        QVERIFY(step["steady_state_error"].toDouble() <= 0.5);
        QCOMPARE(at(r.report, "target.identity_switches"), 0.0);
        QCOMPARE(at(r.report, "safety.watchdog_holds"), 0.0);
    }
    // The paper's rig (Figure 8): about 3 s rise time, and about 18 % overshoot. Its gains on
    // this cell rise as slowly (3.13-3.15 s over seeds 1-3), but overshoot only 0.5-0.9 %: the
    // profile's rate is chosen for the rise time (resources/gains/paper.json), and whatever
    // made the paper's rig overshoot (its robot controller's own dynamics, unknown) is not
    // simulated. The test asserts what the run does, the rise and the small overshoot.
    void paperGainsRiseAsSlowlyAsThePaperWithLessOvershoot() {
        const Run r = runOperator({"--scenario", "paper-tracking", "--mode", "step", "--gains",
                                   "paper", "--duration", "12"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        const QJsonObject step = r.report.value("step").toObject();
        qInfo("paper x step 70 mm: rise %.3f s, overshoot %.2f %%, settling %.3f s",
              step["rise_time_s"].toDouble(), step["overshoot_pct"].toDouble(),
              step["settling_time_s"].toDouble());
        QVERIFY(step["valid"].toBool());
        QVERIFY(step["rise_time_s"].toDouble() > 2.8);
        QVERIFY(step["rise_time_s"].toDouble() < 3.5);
        QVERIFY(step["overshoot_pct"].toDouble() < 1.5);
    }
    void contourReachesTheEndAtTheSetDistance() {
        const Run r =
            runOperator({"--scenario", "contour-car", "--mode", "contour", "--duration", "20"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        qInfo(
            "contour: standoff rms %.2f mm, tilt rms %.2f deg, path deviation rms %.3f mm, speed "
            "%.1f mm/s",
            at(r.report, "error.standoff_mm.rms"), at(r.report, "error.tilt_deg.rms"),
            at(r.report, "path.path_deviation_mm.rms"), at(r.report, "path.speed_mm_s.mean"));
        QVERIFY(r.report.value("path").toObject().value("reached_end").toBool());
        // Seeds 1-3: standoff RMS 1.6-2.7 mm, tilt RMS 2.7-2.9 deg, path deviation RMS
        // 0.04 mm, mean speed 48.0-48.4 mm/s.
        QVERIFY(at(r.report, "error.standoff_mm.rms") <= 3.0);
        QVERIFY(at(r.report, "error.tilt_deg.rms") <= 3.2);
        QVERIFY(at(r.report, "path.path_deviation_mm.rms") <= 0.1);
        // Constant speed along the surface: 50 mm/s by default.
        QVERIFY(std::abs(at(r.report, "path.speed_mm_s.mean") - 50.0) <= 3.5);
    }
    // The moving target at 100 mm/s among its twins, hidden in part by the turntable plates.
    // The issue's figures for the paper's scene at the paper's speed, for the issue's 60 s.
    void trackingKeepsTheTargetThroughOcclusion() {
        const Run r =
            runOperator({"--scenario", "paper-tracking", "--mode", "track", "--duration", "60"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        vgr::test::logTrackFigures("track 100 mm/s", r.report);
        QCOMPARE(at(r.report, "target.identity_switches"), 0.0);
        QCOMPARE(at(r.report, "target.lost_events"), 0.0);
        QVERIFY(at(r.report, "target.locked_fraction") >= 0.99);
        // Seeds 1-2: lateral RMS 0.90-0.92 mm, standoff RMS 0.96 mm, yaw RMS 1.90-1.91
        // deg (the yaw is the blob's major axis, measured, whatever the gains).
        QVERIFY(at(r.report, "error.lateral_mm.rms") <= 1.3);
        QVERIFY(at(r.report, "error.standoff_mm.rms") <= 1.4);
        QVERIFY(at(r.report, "error.yaw_deg.rms") <= 2.2);
    }
    // Five times the paper's speed: the identity holds and the lateral error is within the
    // issue's 10 mm RMS (8.5 to 9.0 mm over seeds 1 to 3; the loop's tightest bend needs
    // 6800 mm/s^2 and lasts four frames). It was 46 mm with a velocity-only feed-forward.
    void fastTargetKeepsItsIdentity() {
        const Run r = runOperator({"--scenario", "paper-tracking", "--mode", "track", "--duration",
                                   "12", "--target-speed", "500"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        qInfo("track 500 mm/s: locked %.3f, switches %g, lateral rms %.2f mm",
              at(r.report, "target.locked_fraction"), at(r.report, "target.identity_switches"),
              at(r.report, "error.lateral_mm.rms"));
        QCOMPARE(at(r.report, "target.identity_switches"), 0.0);
        QCOMPARE(at(r.report, "target.lost_events"), 0.0);
        QVERIFY(at(r.report, "target.locked_fraction") >= 0.99);
        QVERIFY(at(r.report, "error.lateral_mm.rms") <= 10.0);
    }
    // The defaults at the ends of the standoff range they support, 400 and 800 mm, 20 s each.
    // At 400 mm the plate (120 x 100 mm) held on the optical axis reaches into the left image's
    // band with no stereo partner (f B / z = 225 px): it is held 40 mm right of the axis
    // instead, where both cameras see it whole. Measured: 400 mm locked 0.977, lateral RMS
    // 1.61 mm, standoff RMS 4.41 mm (the approach from 772 mm), centre 40.1 mm; 800 mm locked
    // 1.000, lateral 0.85 mm, standoff 0.29 mm, centre 0 (before: lost at 23.6 s at 400 mm,
    // locked 0.34 over 20 s).
    void defaultsHoldTheTargetAtTheEndsOfTheStandoffRange() {
        struct End {
            const char* standoff;
            double minLocked, maxLateral, maxStandoff, minCentre, maxCentre;
        };
        for (const End e :
             {End{"400", 0.96, 2.0, 5.0, 35.0, 45.0}, End{"800", 0.99, 1.1, 0.5, 0.0, 0.0}}) {
            const Run r = runOperator({"--scenario", "paper-tracking", "--mode", "track",
                                       "--duration", "20", "--standoff", e.standoff});
            QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
            qInfo(
                "standoff %s mm: locked %.3f, lateral rms %.2f mm, standoff rms %.2f mm, "
                "centre %.1f mm",
                e.standoff, at(r.report, "target.locked_fraction"),
                at(r.report, "error.lateral_mm.rms"), at(r.report, "error.standoff_mm.rms"),
                at(r.report, "centre_setpoint_x_mm.max"));
            QCOMPARE(at(r.report, "target.identity_switches"), 0.0);
            QCOMPARE(at(r.report, "target.lost_events"), 0.0);
            QVERIFY(at(r.report, "target.locked_fraction") >= e.minLocked);
            QVERIFY(at(r.report, "error.lateral_mm.rms") <= e.maxLateral);
            QVERIFY(at(r.report, "error.standoff_mm.rms") <= e.maxStandoff);
            QVERIFY(at(r.report, "centre_setpoint_x_mm.max") >= e.minCentre);
            QVERIFY(at(r.report, "centre_setpoint_x_mm.max") <= e.maxCentre);
        }
    }
    // A turntable plate as the target, hidden each turn by the identical plate on the bridge
    // above it, for the issue's 60 s. What the product must do: follow it for the whole run
    // (never lost, every frame tracked), never take a twin for it on any frame, and keep the
    // camera over it within a lateral bound. Through each full hide the track coasts along the
    // steady turn it learnt from whole views (the plane of the turn kept), and the robot follows
    // that prediction for its configured 0.5 s, then holds.
    // Measured, seeds 1-3: 0 losses, 1749 of 1749 frames tracked, 79.8-80.4 % of them with a
    // measured position (the plate is fully hidden for about 0.5 s of each 4 s turn and partly
    // hidden around that), 151-170 frames following the prediction, lateral RMS 10.1-12.8 mm
    // (p95 13.6-20.3 mm; the hold at the end of each hide). The lateral figure is sensitive to
    // rounding over the 14 hides: a change that moved one frame's yaw by 1e-14 deg took seed 1
    // from 6.4 to 12.8 mm. The bound sits above the worst seed, not on one run.
    void turntableTargetIsFollowedForTheWholeRun() {
        const Run r = runOperator({"--scenario", "paper-tracking", "--mode", "track", "--target",
                                   "turntable-a", "--duration", "60"});
        QVERIFY2(!r.report.isEmpty(), qPrintable(r.stderrText));
        const double measured = at(r.report, "target.locked_fraction");
        const double lateral = at(r.report, "error.lateral_mm.rms");
        qInfo(
            "turntable-a: measured %.3f of %g frames (tracked %g), lost %g, switches %g, frames "
            "on a wrong object %g, following the prediction %g, lateral rms %.1f mm; %s",
            measured, at(r.report, "target.frames_since_start"),
            at(r.report, "target.tracked_frames"), at(r.report, "target.lost_events"),
            at(r.report, "target.identity_switches"), at(r.report, "target.frames_on_wrong_object"),
            at(r.report, "target.following_prediction_frames"), lateral,
            qPrintable(r.report.value("final_status").toString()));
        QCOMPARE(r.exitCode, 0);  // finished as asked, not stopped by a loss
        QCOMPARE(at(r.report, "target.lost_events"), 0.0);
        QCOMPARE(at(r.report, "target.tracked_frames"), at(r.report, "target.frames_since_start"));
        QCOMPARE(at(r.report, "target.identity_switches"), 0.0);
        QCOMPARE(at(r.report, "target.frames_on_wrong_object"), 0.0);
        QVERIFY(at(r.report, "target.following_prediction_frames") > 0);
        QVERIFY(measured >= 0.78);
        QVERIFY(lateral <= 13.5);
    }
    void badOptionsAreRefusedWithAMessage() {
        struct Case {
            QStringList args;
            QString says;
        };
        const QList<Case> cases{
            {{"--scenario", "no-such-scene"}, "no-such-scene"},
            {{"--scenario", "/nonexistent/cell.json"}, "cell.json"},
            {{"--mode", "dance"}, "--mode 'dance'"},
            {{"--duration", "-3"}, "--duration"},
            {{"--scenario", "paper-tracking", "--target", "ghost"}, "ghost"},
            {{"--scenario", "paper-tracking", "--target", "static-1", "--target-speed", "200"},
             "scripted path"},
            {{"--gains", "nope"}, "nope"},
            {{"--step-axis", "w", "--mode", "step"}, "--step-axis"},
        };
        for (const Case& c : cases) {
            const Run r = runOperator(c.args, 60000);
            QVERIFY2(r.exitCode != 0, qPrintable(c.args.join(' ')));
            QVERIFY2(r.stderrText.contains(c.says),
                     qPrintable(c.args.join(' ') + " said: " + r.stderrText));
        }
    }
    void badSceneFileNamesTheField() {
        QTemporaryDir dir;
        const QString path = dir.filePath("broken.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"name": "broken", "objects": [{"name": "p", "size_mm": [100, 100, -2]}]})");
        f.close();
        const Run r = runOperator({"--scenario", path}, 60000);
        QVERIFY(r.exitCode != 0);
        QVERIFY2(r.stderrText.contains("broken.json"), qPrintable(r.stderrText));
        QVERIFY2(r.stderrText.contains("objects[0]"), qPrintable(r.stderrText));
    }
};

QTEST_GUILESS_MAIN(TestHeadlessRuns)
#include "test_closedloop_headless_runs.moc"
