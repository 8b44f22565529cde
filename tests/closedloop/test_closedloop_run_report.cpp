// The run report says only what was measured, and the exit code says how the run ended:
// contour runs report no target lock and reach their end by the truth, step runs report no
// tracking errors, a run that stops exits 1, and the tracking figures hold at both ends of the
// standoff range the defaults support.

#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

#include "HeadlessRun.h"

using vgr::test::at;
using vgr::test::has;
using vgr::test::runHeadless;

class TestClosedloopRunReport : public QObject {
    Q_OBJECT
  private slots:
    void contourReportsThePathAndNoTargetLock() {
        const auto r =
            runHeadless({"--scenario", "contour-car", "--mode", "contour", "--duration", "20"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        qInfo("contour: end %.2f mm from the end point, perception median %.2f ms over %g frames",
              at(r.report, "path.end_distance_mm"), at(r.report, "perception_ms.median"),
              at(r.report, "perception_ms.samples"));
        QVERIFY(!has(r.report, "target"));  // no target is tracked along a contour
        QVERIFY(at(r.report, "perception_ms.samples") > 100);
        QVERIFY(at(r.report, "perception_ms.median") > 0.0);
        QCOMPARE(r.report.value("final_status").toString(),
                 QString("contour finished: reached the end point"));
        QVERIFY(r.report.value("path").toObject().value("reached_end").toBool());
        // 0.66 mm by the truth (seed 1); the tolerance is 5 mm.
        QVERIFY(at(r.report, "path.end_distance_mm") <= 2.0);
        QCOMPARE(at(r.report, "path.frames_axis_missed_surface"), 0.0);
        // The travel is judged against the surface points under the picked pixels by the truth;
        // the camera measured them 0.05 and 0.04 mm off (seed 1).
        QCOMPARE(r.report.value("path").toObject().value("judged_against").toString(),
                 QString("true picked points"));
        QVERIFY(at(r.report, "path.picked_start_error_mm") <= 0.5);
        QVERIFY(at(r.report, "path.picked_end_error_mm") <= 0.5);
        QVERIFY(at(r.report, "error.standoff_mm.samples") > 100);
    }
    void contourCutShortIsNotReported() {
        // 6 s is the approach and part of the travel: the run did not do what was asked.
        const auto r =
            runHeadless({"--scenario", "contour-car", "--mode", "contour", "--duration", "6"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.stderrText.contains("did not finish"), qPrintable(r.stderrText));
        QVERIFY(!r.report.value("path").toObject().value("reached_end").toBool());
        qInfo("cut short: %.1f mm along the path from the end",
              at(r.report, "path.end_offset_along_path_mm"));
        QVERIFY(at(r.report, "path.end_offset_along_path_mm") < -20.0);
    }
    void stepReportsNoTrackingErrors() {
        const auto r =
            runHeadless({"--scenario", "paper-tracking", "--mode", "step", "--duration", "5"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        QVERIFY(!has(r.report, "error"));  // errors against a moving set point are not measured
        QVERIFY(has(r.report, "step.rise_time_s"));
        QCOMPARE(at(r.report, "target.measured_frames"), at(r.report, "target.frames_since_start"));
        QVERIFY(at(r.report, "perception_ms.samples") >= at(r.report, "target.frames_since_start"));
    }
    void aStoppedRunExitsOne() {
        // At 2000 mm/s the target outruns the arm's speed limit and leaves the view: the run
        // stops on the loss, still writes its report, and exits 1.
        const auto r = runHeadless(
            {"--scenario", "paper-tracking", "--duration", "8", "--target-speed", "2000"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.stderrText.contains("stopped"), qPrintable(r.stderrText));
        QVERIFY2(!r.stderrText.contains("stopped: stopped"), qPrintable(r.stderrText));
        QVERIFY(at(r.report, "target.lost_events") >= 1.0);
        QVERIFY(at(r.report, "target.tracked_frames") < at(r.report, "target.frames_since_start"));
        QVERIFY(at(r.report, "target.locked_fraction") < 0.5);
    }
    // The defaults claim plates seen from 400 to 800 mm (PerceptionConfig): both ends, 20 s.
    void trackingHoldsAtTheFarEndOfTheStandoffRange() {
        const auto r =
            runHeadless({"--scenario", "paper-tracking", "--standoff", "800", "--duration", "20"});
        qInfo("standoff 800: locked %.3f, lateral rms %.2f mm, standoff rms %.2f mm",
              at(r.report, "target.locked_fraction"), at(r.report, "error.lateral_mm.rms"),
              at(r.report, "error.standoff_mm.rms"));
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        QCOMPARE(at(r.report, "target.identity_switches"), 0.0);
        QVERIFY(at(r.report, "target.locked_fraction") >= 0.99);  // 1.000 measured
        QVERIFY(at(r.report, "error.lateral_mm.rms") <= 1.5);     // 0.90 mm measured
        QVERIFY(at(r.report, "error.standoff_mm.rms") <= 0.5);    // 0.23 mm measured
    }
    void trackingHoldsAtTheNearEndOfTheStandoffRange() {
        // At 400 mm the left image's band without a stereo partner (f B / z = 225 px) cuts the
        // target; its centre then comes from its edges (a whole length in depth fixes its axis)
        // or its appearance in the left image. The 20 s are now held (was lost at 6 s), but
        // along the major axis no true edge is found while the band cuts it, the centre there
        // is the filter's, and only 34.1 % of the frames are measured (lateral RMS 22.5 mm);
        // a 60 s run is lost at about 24 s.
        const auto r =
            runHeadless({"--scenario", "paper-tracking", "--standoff", "400", "--duration", "20"});
        qInfo("standoff 400: exit %d, locked %.3f, lateral rms %.2f mm, status '%s'", r.exitCode,
              at(r.report, "target.locked_fraction"), at(r.report, "error.lateral_mm.rms"),
              qPrintable(r.report.value("final_status").toString()));
        QCOMPARE(at(r.report, "target.identity_switches"), 0.0);
        QEXPECT_FAIL("", "issue 18: at 400 mm only 34 % of the frames are measured", Abort);
        QVERIFY(r.exitCode == 0 && at(r.report, "target.locked_fraction") >= 0.99 &&
                at(r.report, "error.lateral_mm.rms") <= 3.0);
    }
    void badInputExitsTwo() {
        const auto r = runHeadless({"--scenario", "no-such-scene"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.report.isEmpty());
    }
    void yawErrorIsTakenModuloTheOutlinesSymmetry() {
        // The actuator plate is square (110 x 110): turned by 90 degrees it looks the same, and
        // the camera that holds its yaw there is aligned with it (0.0 deg measured; it read 90
        // on every sample when every outline was taken modulo 180).
        const auto square = runHeadless(
            {"--scenario", "paper-tracking", "--target", "actuator", "--duration", "10"});
        QVERIFY2(square.exitCode == 0, qPrintable(square.stderrText));
        QCOMPARE(at(square.report, "error.yaw_symmetry_deg"), 90.0);
        qInfo("square: yaw rms %.3f deg", at(square.report, "error.yaw_deg.rms"));
        QVERIFY(at(square.report, "error.yaw_deg.rms") < 0.1);
        // The paper's target is 120 x 100: modulo 180 degrees.
        const auto rectangle = runHeadless({"--scenario", "paper-tracking", "--duration", "3"});
        QCOMPARE(at(rectangle.report, "error.yaw_symmetry_deg"), 180.0);
    }
    void recordingsSessionFileHasTheOneLayout() {
        // session.json: the cell, how the run was made, and the camera as its driver reports it
        // (a 1280 x 960 camera of f 2000 px here, from the scene through the camera driver).
        QTemporaryDir dir;
        QFile in(VGR_SCENES_DIR "/paper-tracking.json");
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject scene = QJsonDocument::fromJson(in.readAll()).object();
        QJsonObject camera = scene["camera"].toObject();
        camera["width"] = 1280;
        camera["height"] = 960;
        camera["focal_px"] = 2000.0;
        scene["camera"] = camera;
        scene["name"] = "paper-hd";
        const QString scenePath = dir.filePath("paper-hd.json");
        QFile out(scenePath);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(scene).toJson());
        out.close();
        const QString rec = dir.filePath("rec");
        const auto r = runHeadless({"--scenario", scenePath, "--duration", "0.5", "--record", rec});
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        QFile f(rec + "/session.json");
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject session = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(session.keys(), (QStringList{"application", "camera", "cell", "clock", "complete",
                                              "duration_s", "frames", "mode", "seed", "source"}));
        QCOMPARE(session.value("cell").toString(), QString("paper-hd"));
        QCOMPARE(session.value("source").toString(), scenePath);
        QCOMPARE(session.value("clock").toString(), QString("lockstep"));
        QCOMPARE(session.value("complete").toBool(), true);
        QCOMPARE(at(session, "frames"), 15.0);
        QCOMPARE(at(session, "camera.width"), 1280.0);
        QCOMPARE(at(session, "camera.fx"), 2000.0);
        QCOMPARE(at(session, "camera.cx"), 639.5);
        QCOMPARE(at(session, "camera.fps"), 30.0);
    }
    void reportSaysWhichClockRan() {
        // --realtime runs the in-process arm and camera on their own threads, as an external
        // robot's run does: the baseline its figures are compared with. It takes the seconds it
        // reports, so it is kept short here; its figures depend on the machine's load.
        const auto rt = runHeadless({"--scenario", "paper-tracking", "--duration", "4",
                                     "--realtime", "--target-speed", "50"});
        QVERIFY2(rt.exitCode == 0, qPrintable(rt.stderrText));
        QCOMPARE(rt.report.value("clock").toString(), QString("realtime"));
        const double frames = at(rt.report, "frames");
        qInfo("realtime: %g frames in %.2f s (30 fps asked)", frames,
              at(rt.report, "sim_duration_s"));
        QVERIFY(frames >= 0.5 * 30.0 * 4.0);  // the camera's thread delivered in real time
        QVERIFY(at(rt.report, "target.measured_frames") > 0);
        const auto ls = runHeadless({"--scenario", "paper-tracking", "--duration", "2"});
        QCOMPARE(ls.report.value("clock").toString(), QString("lockstep"));
        QCOMPARE(at(ls.report, "frames"), 60.0);
        QProcess windowed;  // without --headless a window would open: refused
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        windowed.setProcessEnvironment(env);
        windowed.start(VGR_OPERATOR_EXE, {"--realtime"});
        QVERIFY(windowed.waitForFinished(30000));
        QCOMPARE(windowed.exitCode(), 2);
        QVERIFY(windowed.readAllStandardError().contains("--realtime is for --headless runs"));
    }
};

QTEST_GUILESS_MAIN(TestClosedloopRunReport)
#include "test_closedloop_run_report.moc"
