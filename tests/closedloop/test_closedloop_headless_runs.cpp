// The headless runner as a user runs it: closed loops on the simulated cell, judged on the JSON
// report it writes against the simulator's ground truth; and bad options refused clearly.

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {

struct Run {
    int exitCode = -1;
    QString stderrText;
    QJsonObject report;
};

Run runOperator(const QStringList& args, int timeoutMs = 600000) {
    QTemporaryDir dir;
    const QString reportPath = dir.filePath("report.json");
    QProcess p;
    p.start(VGR_OPERATOR_EXE,
            QStringList{"--headless"} + args + QStringList{"--report", reportPath});
    Run r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        r.stderrText = "timed out";
        return r;
    }
    r.exitCode = p.exitCode();
    r.stderrText = QString::fromUtf8(p.readAllStandardError());
    QFile f(reportPath);
    if (f.open(QIODevice::ReadOnly)) r.report = QJsonDocument::fromJson(f.readAll()).object();
    return r;
}

double at(const QJsonObject& o, const QString& path) {
    QJsonValue v = o;
    for (const QString& key : path.split('.')) v = v.toObject().value(key);
    return v.toDouble(std::nan(""));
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
        QVERIFY(step["overshoot_pct"].toDouble() <= 5.0);
        QVERIFY(step["rise_time_s"].toDouble() <= 0.8);
        QVERIFY(step["rise_time_s"].toDouble() > 0.1);  // a step the robot really had to make
        QVERIFY(step["settling_time_s"].toDouble() <= 1.5);
        QVERIFY(step["steady_state_error"].toDouble() <= 1.0);
        QCOMPARE(at(r.report, "target.identity_switches"), 0.0);
        QCOMPARE(at(r.report, "safety.watchdog_holds"), 0.0);
    }
    void paperGainsAreAsSlowAsThePapers() {
        // The paper's rig: 18 % overshoot and about 3 s rise time. Its gains here rise as slowly.
        const Run r = runOperator({"--scenario", "paper-tracking", "--mode", "step", "--gains",
                                   "paper", "--duration", "12"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        const QJsonObject step = r.report.value("step").toObject();
        qInfo("paper x step 70 mm: rise %.3f s, overshoot %.2f %%, settling %.3f s",
              step["rise_time_s"].toDouble(), step["overshoot_pct"].toDouble(),
              step["settling_time_s"].toDouble());
        QVERIFY(step["valid"].toBool());
        QVERIFY(step["rise_time_s"].toDouble() > 2.0);
        QVERIFY(step["rise_time_s"].toDouble() < 4.5);
    }
    void contourReachesTheEndAtTheSetDistance() {
        const Run r =
            runOperator({"--scenario", "contour-car", "--mode", "contour", "--duration", "20"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        qInfo("contour: standoff rms %.2f mm, tilt rms %.2f deg, speed %.1f mm/s",
              at(r.report, "error.standoff_mm.rms"), at(r.report, "error.tilt_deg.rms"),
              at(r.report, "path.speed_mm_s.mean"));
        QVERIFY(r.report.value("path").toObject().value("reached_end").toBool());
        QVERIFY(at(r.report, "error.standoff_mm.rms") <= 3.0);
        QVERIFY(at(r.report, "error.tilt_deg.rms") <= 3.0);
        QVERIFY(at(r.report, "path.path_deviation_mm.rms") <= 3.0);
        // Constant speed along the surface: 50 mm/s by default.
        QVERIFY(std::abs(at(r.report, "path.speed_mm_s.mean") - 50.0) <= 5.0);
    }
    // The moving target at 100 mm/s among its twins, hidden in part by the turntable plates.
    // The issue's figures for the paper's scene at the paper's speed, for the issue's 60 s.
    void trackingKeepsTheTargetThroughOcclusion() {
        const Run r =
            runOperator({"--scenario", "paper-tracking", "--mode", "track", "--duration", "60"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        qInfo(
            "track 100 mm/s: locked %.3f, lost %g, switches %g, lateral rms %.2f mm, standoff rms "
            "%.2f mm, yaw rms %.2f deg",
            at(r.report, "target.locked_fraction"), at(r.report, "target.lost_events"),
            at(r.report, "target.identity_switches"), at(r.report, "error.lateral_mm.rms"),
            at(r.report, "error.standoff_mm.rms"), at(r.report, "error.yaw_deg.rms"));
        QCOMPARE(at(r.report, "target.identity_switches"), 0.0);
        QCOMPARE(at(r.report, "target.lost_events"), 0.0);
        QVERIFY(at(r.report, "target.locked_fraction") >= 0.99);
        QVERIFY(at(r.report, "error.lateral_mm.rms") <= 3.0);
        QVERIFY(at(r.report, "error.standoff_mm.rms") <= 2.0);
        QVERIFY(at(r.report, "error.yaw_deg.rms") <= 2.0);
    }
    // Five times the paper's speed: the identity holds and the lateral error is within the
    // issue's 10 mm RMS (8.5 to 8.8 mm over seeds 1 to 3; the loop's tightest bend needs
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
    // A turntable plate as the target, hidden each turn by the identical plate on the bridge
    // above it, for the issue's 60 s: no twin is ever taken for it. Its coast follows its arc
    // (within about 12 mm over the 0.6 s it is hidden), but the robot holds while it is hidden,
    // and it comes out where the left image has no stereo partner (the left 150 px at 600 mm):
    // the track is lost there, not switched. A straight coast with the gate's allowances summed
    // instead locked onto another identical plate 170 mm away.
    void turntableTargetKeepsItsIdentity() {
        const Run r = runOperator({"--scenario", "paper-tracking", "--mode", "track", "--target",
                                   "turntable-a", "--duration", "60"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        qInfo("turntable-a: locked %.3f, lost %g, switches %g, frames on a wrong object %g",
              at(r.report, "target.locked_fraction"), at(r.report, "target.lost_events"),
              at(r.report, "target.identity_switches"),
              at(r.report, "target.frames_on_wrong_object"));
        QCOMPARE(at(r.report, "target.identity_switches"), 0.0);
        QCOMPARE(at(r.report, "target.frames_on_wrong_object"), 0.0);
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
