// The hand-eye page on the simulated calibration-board cell, in lockstep: it proposes the poses
// about the board it sees, the control stage visits them through its safety limiter while the
// page takes a sample at each, and the five methods are solved side by side (the best selected,
// another selectable). The saved mount is within 1 mm and 0.2 degrees of the cell's true mount.
// STOP ends the moves at once. The live left image shows the board with its corners and axes.

#include "core/calibration/HandEyeCalibrationFile.h"
#include "ui/HandEyeCalibrationDialog.h"
#include "ui/HandEyeSolutionTable.h"
#include "ui/LiveBoardView.h"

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

}  // namespace

class HandEyeCalibrationDialogTest : public QObject {
    Q_OBJECT

    // The live left image shows the board the page sees, found off the GUI thread: every
    // corner drawn, and the board's axes (x red, y green, z blue) from its pose.
    static void checkLiveViewShowsTheBoard(ui::HandEyeCalibrationDialog& dialog) {
        ui::LiveBoardView* live = dialog.liveView();
        QVERIFY(waitUntil([&] { return live->framesShown() > 0 && live->detection().found(); }));
        const calib::BoardDetection& d = live->detection();
        QCOMPARE(static_cast<int>(d.corners.size()), sceneBoard().cornerCount());
        QVERIFY(live->axes().has_value());
        QVERIFY(!live->pixmap().isNull());
        const QImage& shown = live->shownImage();
        QCOMPARE(shown.size(), QSize(640, 480));
        // A green dot on each corner (the axes, drawn last, cover the few along them).
        int green = 0;
        for (const auto& c : d.corners)
            if (shown.pixelColor(QPoint(qRound(c.x), qRound(c.y))) == QColor(40, 220, 90)) ++green;
        std::printf("live view: %d of %zu corners drawn green, axes from (%.0f, %.0f)\n", green,
                    d.corners.size(), live->axes()->origin.x(), live->axes()->origin.y());
        QVERIFY(green >= static_cast<int>(d.corners.size()) - 8);
        auto colourHalfway = [&](const QPointF& end) {
            return shown.pixelColor(((live->axes()->origin + end) / 2.0).toPoint());
        };
        QCOMPARE(colourHalfway(live->axes()->x), QColor(235, 50, 50));
        QCOMPARE(colourHalfway(live->axes()->y), QColor(40, 220, 90));
        QCOMPARE(colourHalfway(live->axes()->z), QColor(60, 120, 255));
        QVERIFY2(dialog.findChild<QLabel*>("HandEyeLiveState")->text().contains("board found"),
                 qPrintable(dialog.findChild<QLabel*>("HandEyeLiveState")->text()));
        dialog.grab().save(screenshotPath("hand-eye-calibration-live.png"));
    }

  private slots:
    void solvesAndSavesTheMount() {
        const sim::Scene scene = calibrationScene();
        LockstepSimSession session(scene, 1);
        ui::HandEyeCalibrationDialog dialog(session);
        dialog.setBoard(sceneBoard());
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));

        session.renderFrames(true);
        session.advance(0.25);
        session.renderFrames(false);
        QSignalSpy proposed(&dialog, &ui::HandEyeCalibrationDialog::posesProposed);
        dialog.proposePoses();
        QVERIFY(waitUntil([&] { return proposed.count() == 1; }));
        QVERIFY(dialog.plan() != nullptr);
        QCOMPARE(dialog.plan()->acceptedCount(), 16);
        checkLiveViewShowsTheBoard(dialog);

        dialog.runPoses();
        QCOMPARE(session.control().mode(), OperatorMode::Calibrating);
        runPosesAtRest(session, [&](std::size_t) {
            // The page takes the sample itself and reports it taken: the test only turns the
            // event loop until it has.
            const std::size_t before = session.control().calibrationMotion().samplesTaken;
            dialog.refresh();
            waitUntil([&] {
                return !dialog.busy() &&
                       session.control().calibrationMotion().samplesTaken > before;
            });
            return false;
        });
        dialog.refresh();
        std::printf("plan run: %zu samples, phase %s, %.1f simulated s, %llu commands limited\n",
                    dialog.sampleCount(), toString(session.control().calibrationMotion().phase),
                    session.now(),
                    static_cast<unsigned long long>(session.control().clampedCommands()));
        QCOMPARE(session.control().calibrationMotion().phase, calib::HandEyeSequence::Phase::Done);
        QCOMPARE(dialog.sampleCount(), std::size_t(16));

        QSignalSpy solved(&dialog, &ui::HandEyeCalibrationDialog::solved);
        QPushButton* solve = dialog.findChild<QPushButton*>("HandEyeSolve");
        QVERIFY(solve->isEnabled());
        QTest::mouseClick(solve, Qt::LeftButton);
        QVERIFY(waitUntil([&] { return solved.count() == 1; }, 120000));
        QVERIFY(dialog.result().has_value());
        const calib::HandEyeResult& result = *dialog.result();
        for (const auto& s : result.solutions)
            if (s.ok())
                std::printf("%-11s AX-XB %.3f mm %.4f deg, reprojection %.3f px\n",
                            toString(s.method), s.residualMm, s.residualDeg,
                            s.reprojectionPx.value_or(-1.0));
            else
                std::printf("%-11s failed: %s\n", toString(s.method), s.problem.c_str());
        QCOMPARE(dialog.table()->rowCount(), 5);
        QCOMPARE(dialog.table()->currentRow(), result.best);

        const Pose& truth = scene.camera.mount;
        const Pose& mount = result.chosen().cameraInFlange;
        const double mm = (mount.translation() - truth.translation()).norm();
        const double deg = angularDistance(mount.linear(), truth.linear()) / kDeg;
        std::printf("chosen %s: mount %.3f mm and %.4f deg off the truth\n",
                    toString(result.chosen().method), mm, deg);
        // Measured: 0.23 mm and 0.061 degrees (Horaud; four methods agree, Andreff fails).
        QVERIFY2(mm < 1.0, "mount off by 1 mm or more");
        QVERIFY2(deg < 0.2, "mount off by 0.2 degrees or more");
        dialog.grab().save(screenshotPath("hand-eye-calibration.png"));

        // The operator overrides the choice: another method that did not fail.
        int other = -1;
        for (int i = 0; i < 5; ++i)
            if (i != result.best && result.solutions[static_cast<std::size_t>(i)].ok()) other = i;
        QVERIFY(other >= 0);
        dialog.table()->selectRow(other);
        QCOMPARE(dialog.result()->best, other);

        QTemporaryDir dir;
        const QString path = dir.filePath("mount.yaml");
        QVERIFY(dialog.saveTo(path).ok());
        const auto read = calib::readCameraMount(path.toStdString());
        QVERIFY2(read.ok(), read.error().c_str());
        QVERIFY((read->matrix() - dialog.result()->chosen().cameraInFlange.matrix())
                    .cwiseAbs()
                    .maxCoeff() < 1e-9);
    }

    void stopEndsTheMovesAtOnce() {
        LockstepSimSession session(calibrationScene(), 1);
        ui::HandEyeCalibrationDialog dialog(session);
        dialog.setBoard(sceneBoard());
        session.renderFrames(true);
        session.advance(0.25);
        session.renderFrames(false);
        QSignalSpy proposed(&dialog, &ui::HandEyeCalibrationDialog::posesProposed);
        dialog.proposePoses();
        QVERIFY(waitUntil([&] { return proposed.count() == 1; }));
        dialog.runPoses();
        session.advance(1.0);  // in the middle of the first move
        QVERIFY(session.snapshot()->robot.toolVelocity.head<3>().norm() > 1.0);
        QTest::mouseClick(dialog.findChild<QPushButton*>("HandEyeStop"), Qt::LeftButton);
        QCOMPARE(session.stopCalls, 1);
        QCOMPARE(session.control().mode(), OperatorMode::Idle);
        QCOMPARE(session.control().calibrationMotion().phase,
                 calib::HandEyeSequence::Phase::Stopped);
        session.advance(0.5);
        const double speed = session.snapshot()->robot.toolVelocity.head<3>().norm();
        std::printf("0.5 s after STOP: %.3f mm/s\n", speed);
        QVERIFY(speed < 0.5);
        dialog.refresh();
        QVERIFY(dialog.statusLabel()->text().contains("STOP"));
    }
};

QTEST_MAIN(HandEyeCalibrationDialogTest)
#include "test_ui_hand_eye_calibration.moc"
