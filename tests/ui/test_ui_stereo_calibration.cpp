// The guided stereo calibration dialog on the simulated calibration-board cell, in lockstep: the
// board is moved about in front of the standing camera. The dialog keeps only new poses,
// calibrates in a worker while the event loop keeps turning, and reaches the figures of the
// lockstep calibration test (focal length within 0.3 %, baseline within 0.3 mm); its thumbnails
// remove samples; Save writes what --calibrate-stereo reads, and Load samples reads it back.

#include "core/calibration/StereoCalibrationFile.h"
#include "ui/CoverageBars.h"
#include "ui/SampleThumbnails.h"
#include "ui/StereoCalibrationDialog.h"

#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include "CalibrationCell.h"
#include "ScreenshotDir.h"

#include <cstdio>
#include <numbers>

using namespace vgr;
using namespace vgr::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The dialog examines the newest frame; true once it has.
bool examineNewest(ui::StereoCalibrationDialog& dialog) {
    const std::uint64_t before = dialog.framesExamined();
    dialog.refresh();
    return waitUntil([&] { return dialog.framesExamined() > before; });
}

}  // namespace

class StereoCalibrationDialogTest : public QObject {
    Q_OBJECT

  private slots:
    void collectsCalibratesAndSaves() {
        const sim::Scene scene = calibrationScene();
        LockstepSimSession session(scene, 1);
        ui::StereoCalibrationDialog dialog(session);
        dialog.setBoard(sceneBoard());
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));

        // The board moved by hand in front of the standing camera: each new pose is kept, the
        // same pose again is refused.
        session.renderFrames(true);
        const Pose home = poseFromXyzRpy(600, 0, 3, 0, 0, 0);
        // Tilted boards are held up clear of the table.
        const Pose handPoses[] = {home, poseFromXyzRpy(600, 20, 75, 22 * kDeg, 0, 0),
                                  poseFromXyzRpy(600, -20, 75, 0, -22 * kDeg, 0),
                                  poseFromXyzRpy(610, 0, 75, -16 * kDeg, 16 * kDeg, 6 * kDeg),
                                  home};
        std::vector<std::size_t> keptAfter;
        for (const Pose& p : handPoses) {
            session.cell().setObjectOverride("board", p);
            session.advance(0.25);  // 5 frames per second: at least one new frame
            QVERIFY(examineNewest(dialog));
            keptAfter.push_back(dialog.samples().samples().size());
            const auto* last = dialog.lastDetection();
            const auto view = last ? last->view : std::nullopt;
            std::printf("  %s (x %.2f y %.2f size %.2f skew %.2f)\n",
                        qPrintable(dialog.findChild<QLabel*>("CalibrationStatus")->text()),
                        view ? view->x : -1.0, view ? view->y : -1.0, view ? view->size : -1.0,
                        view ? view->skew : -1.0);
        }
        session.cell().setObjectOverride("board", std::nullopt);
        std::printf(
            "board moved by hand: kept %zu %zu %zu %zu, then %zu for the first pose again\n",
            keptAfter[0], keptAfter[1], keptAfter[2], keptAfter[3], keptAfter[4]);
        QCOMPARE(keptAfter[0], std::size_t(1));
        QCOMPARE(keptAfter[3], std::size_t(4));
        QCOMPARE(keptAfter[4], std::size_t(4));  // a duplicate is refused
        QVERIFY(!dialog.calibrateButton()->isEnabled());

        // Then the board is carried about: shifted, tilted both ways about both axes, held up
        // clear of the table. The dialog keeps whichever poses are new.
        std::size_t offered = 0;
        for (double roll : {-20.0, 0.0, 20.0})
            for (double pitch : {-20.0, 0.0, 20.0})
                for (auto [dx, dy] :
                     {std::pair{-30.0, -30.0}, std::pair{30.0, 30.0}, std::pair{-30.0, 30.0},
                      std::pair{30.0, -30.0}, std::pair{0.0, 0.0}}) {
                    // Nearer and farther by turns: the size bar.
                    const double z = offered % 2 == 0 ? 110.0 : 40.0;
                    session.cell().setObjectOverride(
                        "board", poseFromXyzRpy(600 + dx, dy, z, roll * kDeg, pitch * kDeg,
                                                0.25 * (dx + dy) * kDeg));
                    session.advance(0.2);  // one frame at 5 frames per second
                    QVERIFY(examineNewest(dialog));
                    ++offered;
                }
        session.cell().setObjectOverride("board", std::nullopt);
        session.renderFrames(false);
        const std::size_t collected = dialog.samples().samples().size();
        std::printf(
            "after %zu more board poses: %zu samples; coverage X %d Y %d size %d skew %d %%\n",
            offered, collected, dialog.coverageBars()->percent()[0],
            dialog.coverageBars()->percent()[1], dialog.coverageBars()->percent()[2],
            dialog.coverageBars()->percent()[3]);
        QVERIFY(collected >= std::size_t(ui::StereoCalibrationDialog::kEnoughSamples));
        QCOMPARE(dialog.thumbnails()->count(), static_cast<int>(collected));

        // Removing a thumbnail removes its sample.
        dialog.thumbnails()->setCurrentRow(2);
        dialog.thumbnails()->setFocus();
        QTest::keyClick(dialog.thumbnails(), Qt::Key_Delete);
        QCOMPARE(dialog.samples().samples().size(), collected - 1);
        QCOMPARE(dialog.thumbnails()->count(), static_cast<int>(collected - 1));
        QVERIFY(dialog.calibrateButton()->isEnabled());

        // Calibrate: a worker, while the event loop keeps turning.
        int ticks = 0;
        QTimer ticker;
        connect(&ticker, &QTimer::timeout, [&] { ++ticks; });
        ticker.start(10);
        QElapsedTimer wall;
        wall.start();
        QTest::mouseClick(dialog.calibrateButton(), Qt::LeftButton);
        QVERIFY(dialog.calibrating());
        QVERIFY(!dialog.calibrateButton()->isEnabled());
        QVERIFY(waitUntil([&] { return !dialog.calibrating(); }, 120000));
        const double seconds = wall.elapsed() / 1000.0;
        ticker.stop();
        std::printf("calibrated in %.2f s of wall time; the 10 ms timer ticked %d times\n", seconds,
                    ticks);
        // The loop turned through the calibration: at least a tick per 50 ms on a loaded machine.
        QVERIFY(ticks >= static_cast<int>(seconds * 20.0) - 2);
        QVERIFY2(dialog.calibration() != nullptr,
                 qPrintable(dialog.findChild<QLabel*>("CalibrationStatus")->text()));
        const calib::StereoCalibration& c = *dialog.calibration();
        const double focal = scene.camera.focalPx;
        double focalError = 0.0;
        for (const cv::Mat& K : {c.K1, c.K2})
            focalError = std::max({focalError, std::abs(K.at<double>(0, 0) / focal - 1.0),
                                   std::abs(K.at<double>(1, 1) / focal - 1.0)});
        const double trueBaseline = scene.camera.rightInLeft().translation().norm();
        const double baselineError = std::abs(c.baselineMm() - trueBaseline);
        std::printf(
            "dialog: RMS %.3f px, epipolar %.3f px, focal %.4f %% off, baseline %.3f mm "
            "(true %.3f, %.3f off), %zu views\n",
            c.rms, c.epipolarRmsPx, 100.0 * focalError, c.baselineMm(), trueBaseline, baselineError,
            c.views.size());
        // Measured: RMS 0.083 px, focal 0.14 % off, baseline 0.07 mm off (the lockstep test, from
        // the 16 hand-eye poses: RMS 0.081 px, focal 0.19 % off, baseline 0.04 mm off).
        QVERIFY2(focalError < 0.0025, "focal length off by 0.25 % or more");
        QVERIFY2(baselineError < 0.15, "baseline off by 0.15 mm or more");
        QVERIFY(c.rms < 0.12);
        QVERIFY(dialog.resultLabel()->text().contains("RMS"));

        // Live: the epipolar error and the square size while the board is in view.
        session.renderFrames(true);
        session.advance(0.25);
        QVERIFY(examineNewest(dialog));
        const calib::PairDetection* live = dialog.lastDetection();
        QVERIFY(live && live->epipolar && live->squareMm);
        std::printf("live: epipolar %.3f px RMS, square %.3f mm (30 mm)\n", live->epipolar->rmsPx,
                    *live->squareMm);
        // Measured: 0.14 px and 30.05 mm.
        QVERIFY(live->epipolar->rmsPx < 0.25);
        QVERIFY(std::abs(*live->squareMm - 30.0) < 0.1);
        QVERIFY(dialog.liveLabel()->text().contains("square"));
        dialog.grab().save(screenshotPath("stereo-calibration.png"));

        // Save: the YAML and the images as --calibrate-stereo reads them.
        QTemporaryDir dir;
        const QString folder = dir.filePath("session");
        QVERIFY(dialog.saveTo(folder).ok());
        const auto read =
            calib::readStereoCalibration(QDir(folder).filePath("stereo.yaml").toStdString());
        QVERIFY2(read.ok(), read.error().c_str());
        const QStringList lefts = QDir(folder).entryList({"left-*.png"});
        QCOMPARE(lefts.size(), static_cast<int>(collected - 1));
        QVERIFY(QFile::exists(QDir(folder).filePath("right-0001.png")));

        // Loaded again, with the intrinsics kept: only R and T are solved.
        ui::StereoCalibrationDialog again(session);
        again.setBoard(sceneBoard());
        again.loadSamplesFrom(folder);
        QVERIFY(waitUntil([&] { return !again.loading(); }));
        QCOMPARE(again.samples().samples().size(), collected - 1);
        QVERIFY(again.calibrateButton()->isEnabled());
        QVERIFY(again.fixIntrinsicsFrom(QDir(folder).filePath("stereo.yaml")).ok());
        again.startCalibration();
        QVERIFY(waitUntil([&] { return !again.calibrating(); }, 120000));
        QVERIFY(again.calibration() != nullptr);
        QVERIFY(again.calibration()->intrinsicsFixed);
        std::printf("reloaded, intrinsics kept: RMS %.3f px, baseline %.3f mm\n",
                    again.calibration()->rms, again.calibration()->baselineMm());
        QVERIFY(std::abs(again.calibration()->baselineMm() - c.baselineMm()) < 0.2);
    }
};

QTEST_MAIN(StereoCalibrationDialogTest)
#include "test_ui_stereo_calibration.moc"
