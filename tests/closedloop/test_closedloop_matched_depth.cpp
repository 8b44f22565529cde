// The closed loops through the stereo matcher: the simulated cell's cloud matched by the stereo
// pipeline (StereoSGBM on the rendered pair, focused on the tracker's predicted region) instead
// of ray-cast, run headless as a user runs it and judged on the report against the truth.

#include <QtTest>

#include "HeadlessRun.h"

namespace {

using Run = vgr::test::HeadlessRun;
using vgr::test::at;

const QString kMatchedScenes = QStringLiteral(VGR_SCENES_DIR "/matched/");

}  // namespace

class TestMatchedDepth : public QObject {
    Q_OBJECT
  private slots:
    // The paper's scene at 100 mm/s for 60 s, with the ray-cast run's figures (0 switches,
    // locked >= 0.99, lateral <= 3 mm, standoff <= 2 mm RMS). Measured with the frame at
    // 1/4, seeds 1-3: locked 0.997-1.000, lateral RMS 1.07-1.39 mm, standoff RMS 1.16-1.20 mm (at
    // 1/2: lateral 1.15-1.69 mm, standoff 1.19-1.25 mm). Before the texture threshold (the table's
    // guessed depth joined the target's blob) it was lost within 2 s; before the target's depth
    // came from its plane, the 5 x 5 window's pixel-locked depth stepped 4 mm and the standoff
    // was 3.3 mm RMS.
    void paperTrackingKeepsItsFiguresThroughTheMatcher() {
        const Run r = vgr::test::runHeadless({"--scenario", kMatchedScenes + "paper-tracking.json",
                                              "--mode", "track", "--duration", "60"},
                                             900000);
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        vgr::test::logTrackFigures("matched track 100 mm/s", r.report);
        QCOMPARE(at(r.report, "target.identity_switches"), 0.0);
        QCOMPARE(at(r.report, "target.lost_events"), 0.0);
        QVERIFY(at(r.report, "target.locked_fraction") >= 0.99);
        QVERIFY(at(r.report, "error.lateral_mm.rms") <= 1.8);
        QVERIFY(at(r.report, "error.standoff_mm.rms") <= 1.5);
    }
    // The car's contour through the matcher: the end reached, standoff <= 3 mm and tilt <= 3 deg
    // RMS. Measured, seeds 1-3: standoff RMS 1.77-1.90 mm, tilt RMS 2.75-2.94 deg (ray-cast:
    // 1.58 mm, 2.68 deg).
    void contourCarKeepsItsFiguresThroughTheMatcher() {
        const Run r = vgr::test::runHeadless(
            {"--scenario", kMatchedScenes + "contour-car.json", "--mode", "contour"}, 900000);
        QVERIFY2(r.exitCode == 0, qPrintable(r.stderrText));
        qInfo("matched contour: standoff rms %.2f mm, tilt rms %.2f deg, end %.2f mm off",
              at(r.report, "error.standoff_mm.rms"), at(r.report, "error.tilt_deg.rms"),
              at(r.report, "path.end_distance_mm"));
        QVERIFY(r.report.value("path").toObject().value("reached_end").toBool());
        QVERIFY(at(r.report, "error.standoff_mm.rms") <= 3.0);
        QVERIFY(at(r.report, "error.tilt_deg.rms") <= 3.0);
    }
};

QTEST_MAIN(TestMatchedDepth)
#include "test_closedloop_matched_depth.moc"
