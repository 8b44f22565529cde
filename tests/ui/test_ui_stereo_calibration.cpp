// The guided stereo calibration dialog on the simulated calibration-board cell, in lockstep: the
// board is moved in front of the camera, then the robot visits the hand-eye pose plan (the views
// of the lockstep calibration test). The dialog keeps only new poses, calibrates in a worker
// while the event loop keeps turning, and reaches the lockstep test's figures; its thumbnails
// remove samples; Save writes what --calibrate-stereo reads, and Load samples reads it back.

#include "CalibrationCell.h"
#include "ScreenshotDir.h"

#include "core/calibration/HandEyeSampling.h"
#include "core/calibration/StereoCalibrationFile.h"
#include "ui/CoverageBars.h"
#include "ui/SampleThumbnails.h"
#include "ui/StereoCalibrationDialog.h"

#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include <cstdio>
#include <numbers>

using namespace vgr;
using namespace vgr::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

calib::CalibrationBoard sceneBoard() {
    calib::CalibrationBoard b;
    b.cols = 9;
    b.rows = 6;
    b.squareMm = 30.0;
    return b;
}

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
        const Pose handPoses[] = {home, poseFromXyzRpy(600, 0, 3, 12 * kDeg, 0, 0),
                                  poseFromXyzRpy(600, 0, 3, 0, -12 * kDeg, 0),
                                  poseFromXyzRpy(630, 40, 3, 0, 0, 6 * kDeg), home};
        std::vector<std::size_t> keptAfter;
        for (const Pose& p : handPoses) {
            session.cell().setObjectOverride("board", p);
            session.advance(0.25);  // 5 frames per second: at least one new frame
            QVERIFY(examineNewest(dialog));
            keptAfter.push_back(dialog.samples().samples().size());
        }
        session.cell().setObjectOverride("board", std::nullopt);
        std::printf("board moved by hand: kept %zu %zu %zu %zu, then %zu for the first pose again\n",
                    keptAfter[0], keptAfter[1], keptAfter[2], keptAfter[3], keptAfter[4]);
        QCOMPARE(keptAfter[0], std::size_t(1));
        QCOMPARE(keptAfter[3], std::size_t(4));
        QCOMPARE(keptAfter[4], std::size_t(4));  // a duplicate is refused
        QVERIFY(!dialog.calibrateButton()->isEnabled());

        // Then the robot visits the hand-eye plan about the board.
        const auto frame = session.snapshot()->frame;
        const Intrinsics in = session.snapshot()->intrinsics;
        const auto pivot = calib::boardCentreInCamera(
            sceneBoard(), calib::BoardDetector(sceneBoard()).detect(frame->left),
            calib::pinholeCameraMatrix(in.fx, in.fy, in.cx, in.cy), cv::Mat());
        QVERIFY2(pivot.ok(), pivot.error().c_str());
        calib::HandEyePoseSettings settings;
        settings.pivotInFlange = pivot.value();
        settings.moveSpeedMmS = 150.0;
        settings.moveAngularSpeedDegS = 20.0;
        auto plan = calib::planHandEyePoses(session.snapshot()->robot.toolInBase, settings,
                                            session.safetyLimits());
        QVERIFY2(plan.ok(), plan.error().c_str());
        session.renderFrames(false);
        session.startCalibrationMoves(
            std::make_shared<const calib::HandEyePosePlan>(plan.value()));
        runPosesAtRest(session, [&](std::size_t) { return examineNewest(dialog); });
        const std::size_t collected = dialog.samples().samples().size();
        std::printf("after the plan's %d poses: %zu samples; coverage X %d Y %d size %d skew %d %%\n",
                    plan->acceptedCount(), collected, dialog.coverageBars()->percent()[0],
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
        std::printf("calibrated in %.2f s of wall time; the 10 ms timer ticked %d times\n",
                    seconds, ticks);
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
        std::printf("dialog: RMS %.3f px, epipolar %.3f px, focal %.4f %% off, baseline %.3f mm, "
                    "%zu views\n",
                    c.rms, c.epipolarRmsPx, 100.0 * focalError, c.baselineMm(), c.views.size());
        // The lockstep test reaches focal < 0.3 % from its 16 views, baseline within 0.3 mm.
        QVERIFY2(focalError < 0.003, "focal length off by 0.3 % or more");
        QVERIFY(std::abs(c.baselineMm() - scene.camera.baselineMm) < 0.5);
        QVERIFY(c.rms < 0.5);
        QVERIFY(dialog.resultLabel()->text().contains("RMS"));

        // Live: the epipolar error and the square size while the board is in view.
        session.renderFrames(true);
        session.advance(0.25);
        QVERIFY(examineNewest(dialog));
        const calib::PairDetection* live = dialog.lastDetection();
        QVERIFY(live && live->epipolar && live->squareMm);
        std::printf("live: epipolar %.3f px RMS, square %.3f mm (30 mm)\n", live->epipolar->rmsPx,
                    *live->squareMm);
        QVERIFY(live->epipolar->rmsPx < 0.5);
        QVERIFY(std::abs(*live->squareMm - 30.0) < 0.2);
        QVERIFY(dialog.liveLabel()->text().contains("square"));
        dialog.grab().save(screenshotPath("stereo-calibration.png"));

        // Save: the YAML and the images as --calibrate-stereo reads them.
        QTemporaryDir dir;
        const QString folder = dir.filePath("session");
        QVERIFY(dialog.saveTo(folder).ok());
        const auto read = calib::readStereoCalibration(QDir(folder).filePath("stereo.yaml").toStdString());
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
