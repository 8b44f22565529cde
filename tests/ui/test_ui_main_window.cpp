// The main window against a fake session: clicks become the right session calls under zoom
// and pan, STOP works from the button, Esc and Space (even with a text field focused, and
// from a dialog), the state and loop figures are shown, settings are remembered.
#include "core/perception/TargetObservation.h"
#include "ui/CloudRenderer.h"
#include "ui/CloudView.h"
#include "ui/DriverDialog.h"
#include "ui/HandEyeCalibrationDialog.h"
#include "ui/ImageView.h"
#include "ui/LoopStatusBar.h"
#include "ui/MainWindow.h"
#include "ui/ModeBar.h"
#include "ui/StepTestPanel.h"
#include "ui/StereoCalibrationDialog.h"
#include "ui/Theme.h"
#include "ui/TuningPanel.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>

#include "FakeOperatorSession.h"
#include "ModalDialog.h"
#include "ScreenshotDir.h"

using namespace vgr;
using vgr::ui::ImageView;
using vgr::ui::MainWindow;
using vgr::ui::PickMode;

class MainWindowTest : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir dir;
    std::unique_ptr<QSettings> store;
    std::unique_ptr<test::FakeOperatorSession> session;
    std::unique_ptr<MainWindow> window;

    // The widget position that shows the centre of image pixel `px`.
    QPoint widgetPosOf(QPoint px) const {
        const QPointF w = window->imageView()->imageToWidget(QPointF(px) + QPointF(0.5, 0.5));
        return QPoint(int(std::floor(w.x())), int(std::floor(w.y())));
    }

  private slots:
    void initTestCase() { ui::applyOperatorTheme(*qApp); }

    void init() {
        store = std::make_unique<QSettings>(dir.filePath("ui.ini"), QSettings::IniFormat);
        session = std::make_unique<test::FakeOperatorSession>();
        window = std::make_unique<MainWindow>(*session, *store,
                                              QStringList{"sim:paper-tracking", "sim:contour-car"});
        window->resize(1560, 960);
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        window->refresh();
    }
    void cleanup() {
        window.reset();
        session.reset();
        store.reset();
    }

    void trackClickSelectsThePixelUnderZoomAndPan() {
        ImageView* view = window->imageView();
        QCOMPARE(view->image().size(), QSize(640, 480));
        view->setView(3.0, QPointF(400.0, 300.0));
        // At zoom 3 around (400, 300), pixel (410, 290) lies 30 widget px right, 30 up.
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPosOf({410, 290}));
        QCOMPARE(session->selections.size(), size_t(1));
        QCOMPARE(session->selections[0], cv::Point2i(410, 290));
        QCOMPARE(session->startTrackingCalls, 1);  // starts at once: the paper's behaviour
        // Independently of the view's own mapping: the widget centre shows the view centre.
        QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(view->width() / 2, view->height() / 2));
        QCOMPARE(session->selections[1], cv::Point2i(400, 300));
        // Start on click off: a click selects only, Start begins tracking.
        window->modeBar()->setStartOnSelect(false);
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPosOf({200, 100}));
        QCOMPARE(session->startTrackingCalls, 2);
        QTest::mouseClick(window->modeBar()->startButton(), Qt::LeftButton);
        QCOMPARE(session->startTrackingCalls, 3);
        QCOMPARE(store->value("track/startOnSelect").toBool(), false);
    }

    void contourTwoClicksSetStartAndEnd() {
        window->modeBar()->setPickMode(PickMode::Contour);
        ImageView* view = window->imageView();
        view->setView(2.0, QPointF(320.0, 240.0));
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPosOf({250, 200}));
        QCOMPARE(session->contourCalls.size(), size_t(1));
        QCOMPARE(session->contourCalls[0].startPx, cv::Point2i(250, 200));
        QVERIFY(!session->contourCalls[0].hasEnd);
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPosOf({390, 280}));
        QCOMPARE(session->contourCalls.size(), size_t(2));
        QCOMPARE(session->contourCalls[1].startPx, cv::Point2i(250, 200));
        QCOMPARE(session->contourCalls[1].endPx, cv::Point2i(390, 280));
        QVERIFY(session->contourCalls[1].hasEnd);
        // Re-pick before starting: a click near the end moves the end.
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPosOf({380, 270}));
        QCOMPARE(session->contourCalls.back().endPx, cv::Point2i(380, 270));
        QCOMPARE(session->contourCalls.back().startPx, cv::Point2i(250, 200));
        QCOMPARE(session->selections.size(), size_t(0));
        QTest::mouseClick(window->modeBar()->startButton(), Qt::LeftButton);
        QCOMPARE(session->startContourCalls, 1);
        window->refresh();
        view->resetView();
        window->cloudView()->renderNow();
        window->grab().save(test::screenshotPath("main_window_contour.png"));
    }

    void stopFromButtonEscAndSpace() {
        QTest::mouseClick(window->modeBar()->stopButton(), Qt::LeftButton);
        QCOMPARE(session->stopCalls, 1);
        QTest::keyClick(window.get(), Qt::Key_Escape);
        QCOMPARE(session->stopCalls, 2);
        QTest::keyClick(window->imageView(), Qt::Key_Space);
        QCOMPARE(session->stopCalls, 3);
        // Space on a focused Start button stops and does not start.
        window->modeBar()->startButton()->setFocus();
        QTest::keyClick(window->modeBar()->startButton(), Qt::Key_Space);
        QCOMPARE(session->stopCalls, 4);
        QCOMPARE(session->startTrackingCalls, 0);
        // Esc stops from a text field too; Space there types.
        QLineEdit* edit = new QLineEdit(window.get());
        edit->show();
        QTest::keyClick(edit, Qt::Key_Escape);
        QCOMPARE(session->stopCalls, 5);
        QTest::keyClick(edit, Qt::Key_Space);
        QCOMPARE(session->stopCalls, 5);
        QCOMPARE(edit->text(), QString(" "));
        // And from an open modal dialog.
        QTimer::singleShot(50, [this] {
            QWidget* dialog = QApplication::activeModalWidget();
            if (dialog) QTest::keyClick(dialog, Qt::Key_Space);
            if (dialog) static_cast<QDialog*>(dialog)->accept();
        });
        QDialog dialog(window.get());
        dialog.exec();
        QCOMPARE(session->stopCalls, 6);
    }

    void stateAndLoopFiguresAreShown() {
        auto s = std::make_shared<SessionSnapshot>(session->current());
        s->mode = OperatorMode::TargetLost;
        s->statusText = "not seen for 1.2 s (occluded)";
        s->stats = LoopStats{29.7, 11.2, 99.8, 0.42, 57.0};
        s->robot.mode = RobotMode::Moving;
        s->robot.linkHealthy = true;
        s->clampedCommands = 3;
        session->publish(s);
        window->refresh();
        const QString summary = window->loopStatus()->summary();
        QVERIFY2(summary.contains("29.7 fps"), qPrintable(summary));
        QVERIFY(summary.contains("11.2 ms"));
        QVERIFY(summary.contains("99.8 Hz ± 0.42 ms"));
        QVERIFY(summary.contains("57 ms"));
        QVERIFY(summary.contains("link OK, moving"));
        QVERIFY(summary.contains("Clamped 3"));
        window->grab().save(test::screenshotPath("main_window_target_lost.png"));
    }

    // A robot driver's link (here what the EGM driver reports) is shown as it is reported; a
    // lost link is shown as down, with the age of the newest message.
    void controllerLinkIsShown() {
        QVERIFY(!window->loopStatus()->summary().contains("EGM"));  // no link reported yet
        auto s = std::make_shared<SessionSnapshot>(session->current());
        s->robot.mode = RobotMode::Idle;
        s->robot.linkHealthy = true;
        s->link.protocol = "EGM";
        s->link.motionName = "EGM";
        s->link.programName = "RAPID";
        s->link.peer = "192.168.125.1:6510";
        s->link.motors = "on";
        s->link.motion = "running";
        s->link.program = "running";
        s->link.messageRateHz = 249.6;
        s->link.intervalJitterMs = 0.19;
        s->link.replyP50Ms = 0.04;
        s->link.sinceLastMessageMs = 2.0;
        session->publish(s);
        window->refresh();
        QString summary = window->loopStatus()->summary();
        QVERIFY2(summary.contains("Robot: link OK, idle · EGM 192.168.125.1:6510 · 250 Hz ± "
                                  "0.19 ms · last 2 ms · motors on · EGM running · RAPID running"),
                 qPrintable(summary));
        QVERIFY(window->loopStatus()->linkToolTip().contains("median 0.040 ms"));
        window->grab().save(test::screenshotPath("main_window_egm_link.png"));

        auto lost = std::make_shared<SessionSnapshot>(*s);
        lost->robot.mode = RobotMode::Disconnected;
        lost->robot.linkHealthy = false;
        lost->link.messageRateHz.reset();
        lost->link.sinceLastMessageMs = 1250.0;
        session->publish(lost);
        window->refresh();
        summary = window->loopStatus()->summary();
        QVERIFY2(summary.contains("link DOWN, disconnected"), qPrintable(summary));
        QVERIFY2(summary.contains("last 1250 ms"), qPrintable(summary));
        QVERIFY(!summary.contains("Hz ±  ms"));
    }

    // A contour that holds for stale camera data most of the time says so in the state and on
    // the image; brief holds do not.
    void frequentHoldsAreShownToTheOperator() {
        auto s = std::make_shared<SessionSnapshot>(session->current());
        s->mode = OperatorMode::ContourRunning;
        s->statusText = "contour running";
        s->holds = HoldSummary{0.6, false, 230.0, 150.0};
        session->publish(s);
        window->refresh();
        const QString state = window->modeBar()->stateText();
        QVERIFY2(state == "Contour running — robot held 60 % of the time", qPrintable(state));
        const QString banner = window->imageView()->bannerText();
        QVERIFY2(banner == "Robot held 60 % of the time: camera data 230 ms old (limit 150 ms)",
                 qPrintable(banner));
        window->grab().save(test::screenshotPath("main_window_holding.png"));

        auto brief = std::make_shared<SessionSnapshot>(*s);
        brief->holds.fraction = 0.05;
        session->publish(brief);
        window->refresh();
        QVERIFY(!window->modeBar()->stateText().contains("holding"));
        QVERIFY(window->imageView()->bannerText().isEmpty());
    }

    // Cell -> Connect to...: the dialog offers the cells, the choice is asked of the app and
    // remembered for the next start.
    void connectToFromTheMenuSwitchesAndRemembers() {
        QAction* connectTo = nullptr;
        for (QAction* a : window->findChildren<QAction*>())
            if (a->text().remove('&').startsWith("Connect to")) connectTo = a;
        QVERIFY(connectTo);
        QSignalSpy requested(window.get(), &MainWindow::driverChangeRequested);
        QObject guard;
        test::whenDialogOpens<ui::DriverDialog>(&guard, [](ui::DriverDialog& d) {
            d.findChild<QListWidget*>()->setCurrentRow(1);
            d.accept();
        });
        connectTo->trigger();
        QCOMPARE(requested.count(), 1);
        QCOMPARE(requested.at(0).at(0).toString(), QString("sim:contour-car"));
        store->sync();
        QCOMPARE(QSettings(dir.filePath("ui.ini"), QSettings::IniFormat)
                     .value("cell/driverUri")
                     .toString(),
                 QString("sim:contour-car"));
    }

    // Cell -> Calibrate stereo… and Calibrate hand-eye… open one dialog each beside the window
    // (a second trigger raises the same one); another cell closes them.
    void calibrationDialogsOpenFromTheCellMenu() {
        auto* stereo = window->findChild<QAction*>("CalibrateStereoAction");
        auto* handEye = window->findChild<QAction*>("CalibrateHandEyeAction");
        QVERIFY(stereo && handEye);
        stereo->trigger();
        handEye->trigger();
        QVERIFY(window->stereoCalibrationDialog() &&
                window->stereoCalibrationDialog()->isVisible());
        QVERIFY(window->handEyeCalibrationDialog() &&
                window->handEyeCalibrationDialog()->isVisible());
        QVERIFY(!window->stereoCalibrationDialog()->isModal());
        auto* first = window->stereoCalibrationDialog();
        stereo->trigger();
        QCOMPARE(window->stereoCalibrationDialog(), first);
        window->setSession(nullptr);
        QVERIFY(window->stereoCalibrationDialog() == nullptr);
        QVERIFY(window->handEyeCalibrationDialog() == nullptr);
        window->setSession(session.get());
    }

    void stepModeStartRunsTheStepTest() {
        window->modeBar()->setPickMode(PickMode::Step);
        QTest::mouseClick(window->modeBar()->startButton(), Qt::LeftButton);
        QCOMPARE(session->stepRequests.size(), size_t(1));
        QCOMPARE(session->stepRequests[0].axis, Axis::X);
        QCOMPARE(session->stepRequests[0].amplitude, 70.0);
        auto s = std::make_shared<SessionSnapshot>(session->current());
        s->mode = OperatorMode::StepTest;
        s->statusText = "x +70 mm";
        s->stepRun = test::makeStepRun(1, Axis::X, 70.0, 0.5);
        session->publish(s);
        window->refresh();
        auto s2 = std::make_shared<SessionSnapshot>(*s);
        s2->stepRun = test::makeStepRun(2, Axis::X, 70.0, 0.75);
        session->publish(s2);
        window->refresh();
        window->cloudView()->renderNow();
        window->grab().save(test::screenshotPath("main_window_step.png"));
    }

    void snapshotsAreReadOnTheTimerAtMost30Hz() {
        QCOMPARE(MainWindow::kRefreshIntervalMs >= 33, true);
        auto s = std::make_shared<SessionSnapshot>(session->current());
        s->frame = test::makePlateFrame(s->intrinsics, {800.0, 650.0, 110.0, 60.0, -30.0}, 2);
        session->publish(s);
        QTRY_VERIFY_WITH_TIMEOUT(
            window->imageView()->image().pixel(320 + 86, 240 - 43) != qRgb(90, 90, 90), 1000);
    }

    void handTargetDragInTheSimulatedCell() {
        // Only a simulator has a hand-moved target: the app gives the window its mover.
        std::vector<cv::Point2i> drags;
        window->setHandTargetMover([&drags](cv::Point2i px) { drags.push_back(px); });
        QVERIFY(window->modeBar()->movePlateButton()->isVisibleTo(window.get()));
        window->modeBar()->movePlateButton()->setChecked(true);
        ImageView* view = window->imageView();
        // Magnified, so that every image pixel has a widget pixel of its own.
        view->setView(2.0, QPointF(320.0, 240.0));
        QTest::mousePress(view, Qt::LeftButton, {}, widgetPosOf({300, 200}));
        QMouseEvent move(QEvent::MouseMove, QPointF(widgetPosOf({320, 210})),
                         view->mapToGlobal(QPointF(widgetPosOf({320, 210}))), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(view, &move);
        QTest::mouseRelease(view, Qt::LeftButton, {}, widgetPosOf({320, 210}));
        QCOMPARE(drags.size(), size_t(2));
        QCOMPARE(drags[0], cv::Point2i(300, 200));
        QCOMPARE(drags[1], cv::Point2i(320, 210));
        QCOMPARE(session->selections.size(), size_t(0));  // dragging is not selecting
        window->setHandTargetMover({});
        QVERIFY(!window->modeBar()->movePlateButton()->isVisibleTo(window.get()));
        QVERIFY(!window->modeBar()->movePlateButton()->isChecked());
    }

    void observationIsDrawnInBothViews() {
        // The plate of the fake frame: 110 mm at 700 mm depth, centred, = 157 px square.
        auto obs = std::make_shared<TargetObservation>();
        obs->status = TargetStatus::Locked;
        obs->centroidPx = {319.5, 239.5};
        obs->pose = Pose::Identity();
        obs->pose.translation() = Eigen::Vector3d(0.0, 0.0, 700.0);
        // Target z toward the camera; x = major axis along image +x.
        obs->pose.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
        const Frame& frame = *session->current().frame;
        obs->explanation.bandPassMask = cv::Mat::zeros(frame.cloud.size(), CV_8UC1);
        for (int y = 0; y < frame.cloud.rows; ++y)
            for (int x = 0; x < frame.cloud.cols; ++x)
                if (frame.cloud.at<cv::Vec3f>(y, x)[2] < 750.0f)
                    obs->explanation.bandPassMask.at<uchar>(y, x) = 255;
        CandidateExplanation chosen;
        chosen.id = 1;
        chosen.bbox = cv::Rect(241, 161, 157, 157);
        chosen.centroidPx = {319.5, 239.5};
        chosen.likelihoodShare = 0.93;
        chosen.chosen = true;
        chosen.reason = "nearest to prediction";
        CandidateExplanation other;
        other.id = 2;
        other.bbox = cv::Rect(460, 300, 60, 40);
        other.likelihoodShare = 0.07;
        other.reason = "too small (0.1 of expected area)";
        obs->explanation.candidates = {chosen, other};
        obs->explanation.decision = "#1: only candidate inside the size and position gates";
        auto s = std::make_shared<SessionSnapshot>(session->current());
        s->observation = obs;
        s->mode = OperatorMode::Tracking;
        s->statusText = "locked";
        session->publish(s);
        window->refresh();
        const ui::ImageOverlay& o = window->imageView()->overlay();
        QVERIFY(o.targetBox.has_value());
        QCOMPARE(*o.targetBox, QRectF(241, 161, 157, 157));
        QCOMPARE(o.blobs.size(), size_t(2));
        QCOMPARE(o.blobs[1].reason, QString("too small (0.1 of expected area)"));
        // Major axis: from the centroid toward +x by half the box (78.5 px), minor toward -y.
        QVERIFY(std::abs(o.majorAxis.p1().x() - 319.5) < 1e-9);
        QVERIFY(std::abs(o.majorAxis.p2().x() - (319.5 + 78.5)) < 1e-6);
        QVERIFY(std::abs(o.majorAxis.p2().y() - 239.5) < 1e-6);
        QVERIFY(o.minorAxis.p2().y() < 239.5);
        window->cloudView()->renderNow();
        QVERIFY(window->cloudView()->renderer().displayedTargetPointCount() > 2000);
        for (QAction* a : window->findChildren<QAction*>())
            if (a->text() == "Candidates" || a->text() == "Band-pass mask") a->setChecked(true);
        window->grab().save(test::screenshotPath("main_window_candidates.png"));

        // Occluded: the pose is a prediction and is drawn as one, with no border.
        auto occluded = std::make_shared<TargetObservation>(*obs);
        occluded->status = TargetStatus::Occluded;
        occluded->pose.translation() = Eigen::Vector3d(70.0, -35.0, 700.0);
        auto s2 = std::make_shared<SessionSnapshot>(*s);
        s2->observation = occluded;
        session->publish(s2);
        window->refresh();
        const ui::ImageOverlay& p = window->imageView()->overlay();
        QVERIFY(!p.targetBox.has_value());
        QVERIFY(p.predicted.has_value());
        QVERIFY(std::abs(p.predicted->x() - (319.5 + 100.0)) < 1e-6);
        QVERIFY(std::abs(p.predicted->y() - (239.5 - 50.0)) < 1e-6);
    }

    void anotherCellFramesTheCloudViewAgain() {
        ui::CloudView* cloud = window->cloudView();
        cloud->renderNow();
        cloud->renderer().rotate(50.0, 20.0);  // the operator turned the cloud
        cloud->renderNow();
        // Another cell, whose camera sees its table at 400 mm.
        test::FakeOperatorSession other;
        auto s = std::make_shared<SessionSnapshot>(other.current());
        s->frame = test::makePlateFrame(s->intrinsics, test::SyntheticPlate{400.0, 330.0}, 1);
        other.publish(s);
        window->setSession(nullptr);
        window->setSession(&other);
        window->refresh();
        cloud->renderNow();
        const QImage afterChange = cloud->lastRender();
        cloud->resetView();
        cloud->renderNow();
        // Framed on the new cloud, as Reset view frames it; not the old rotated view.
        QCOMPARE(afterChange, cloud->lastRender());
        window->setSession(session.get());
    }

    void contourMarkersStayOnTheSurfaceWhenTheCameraMoves() {
        // Picked on the plate (700 mm) and on the table (800 mm) with the camera at the origin.
        auto first = std::make_shared<SessionSnapshot>(session->current());
        auto frame1 = test::makePlateFrame(first->intrinsics, test::SyntheticPlate{}, 1);
        frame1->timestampS = 1.0;
        first->frame = frame1;
        first->robot.timestampS = 1.0;
        session->publish(first);
        window->refresh();
        window->modeBar()->setPickMode(PickMode::Contour);
        ImageView* view = window->imageView();
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPosOf({250, 200}));
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPosOf({500, 400}));
        window->refresh();
        QVERIFY(view->overlay().contourStart && view->overlay().contourEnd);
        QCOMPARE(*view->overlay().contourStart, QPointF(250, 200));
        QCOMPARE(*view->overlay().contourEnd, QPointF(500, 400));

        // The robot moves the camera 35 mm along its x: the plate shifts by 1000 * 35 / 700 =
        // 50 px in the image, the table by 43.75 px; the markers move with them.
        auto moved = std::make_shared<SessionSnapshot>(*first);
        auto frame2 = test::makePlateFrame(
            first->intrinsics, test::SyntheticPlate{800.0, 700.0, 110.0, -35.0, 0.0}, 2);
        frame2->timestampS = 1.5;
        moved->frame = frame2;
        moved->robot.timestampS = 1.5;
        moved->robot.toolInBase.translation() = Eigen::Vector3d(35.0, 0.0, 0.0);
        session->publish(moved);
        window->refresh();
        QVERIFY(view->overlay().contourStart && view->overlay().contourEnd);
        QCOMPARE(*view->overlay().contourStart, QPointF(200, 200));
        QCOMPARE(*view->overlay().contourEnd, QPointF(456, 400));
        // A re-pick now moves the nearer point and keeps the other where it is in this image.
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPosOf({210, 205}));
        QCOMPARE(session->contourCalls.back().startPx, cv::Point2i(210, 205));
        QCOMPARE(session->contourCalls.back().endPx, cv::Point2i(456, 400));
        // Clear forgets the anchors with the points.
        emit window->modeBar()->clearContourClicked();
        window->refresh();
        QVERIFY(!window->hasPendingContour());
        QVERIFY(!view->overlay().contourStart);
    }

    void hiddenCloudTabDoesNoWorkAndCatchesUpWhenShown() {
        ui::CloudView* cloud = window->cloudView();
        cloud->renderNow();
        const int pointsBefore = cloud->renderer().displayedPointCount();
        window->sideTabs()->setCurrentWidget(window->tuningPanel());
        QTest::qWait(2 * ui::CloudView::kMinRenderIntervalMs);
        const int rendersBefore = cloud->renderCount();
        // A new frame with the lower half of the cloud unmeasured arrives behind the tab.
        auto s = std::make_shared<SessionSnapshot>(session->current());
        auto frame = test::makePlateFrame(s->intrinsics, test::SyntheticPlate{}, 2);
        frame->cloud.rowRange(frame->cloud.rows / 2, frame->cloud.rows).setTo(cv::Scalar::all(0));
        s->frame = frame;
        session->publish(s);
        window->refresh();
        QTest::qWait(3 * ui::CloudView::kMinRenderIntervalMs);
        QCOMPARE(cloud->renderCount(), rendersBefore);
        QCOMPARE(cloud->renderer().displayedPointCount(), pointsBefore);
        // Back to the cloud: the newest cloud at once.
        window->sideTabs()->setCurrentWidget(cloud);
        QTest::qWait(3 * ui::CloudView::kMinRenderIntervalMs);
        const int pointsAfter = cloud->renderer().displayedPointCount();
        qInfo("displayed points %d -> %d; renders %d -> %d", pointsBefore, pointsAfter,
              rendersBefore, cloud->renderCount());
        ui::CloudRenderer expected;
        ui::CloudScene halfScene;
        halfScene.frame = frame;
        halfScene.intrinsics = s->intrinsics;
        expected.setScene(halfScene);
        QVERIFY(expected.displayedPointCount() != pointsBefore);
        QCOMPARE(pointsAfter, expected.displayedPointCount());
        QVERIFY(cloud->renderCount() > rendersBefore);
    }

    // The window while tracking, as the overview screenshot shows it: the click selected the
    // pixel under it, the state names the mode with the tracker's status, the image view shows
    // the frame and the cloud view its points, and the screenshot is written.
    void trackingOverviewShowsStateImageAndCloud() {
        QTest::mouseClick(window->imageView(), Qt::LeftButton, {}, widgetPosOf({320, 240}));
        QCOMPARE(session->selections.size(), size_t(1));
        QCOMPARE(session->selections[0], cv::Point2i(320, 240));
        auto s = std::make_shared<SessionSnapshot>(session->current());
        s->mode = OperatorMode::Tracking;
        s->statusText = "locked, identity 0.97";
        s->robot.mode = RobotMode::Moving;
        s->robot.linkHealthy = true;
        session->publish(s);
        window->refresh();
        window->cloudView()->renderNow();
        QTest::qWait(100);
        const QString state = window->modeBar()->stateText();
        QVERIFY2(state == "Tracking — locked, identity 0.97", qPrintable(state));
        QVERIFY2(window->loopStatus()->summary().contains("link OK, moving"),
                 qPrintable(window->loopStatus()->summary()));
        // The fake frame's plate is in the image on screen and in the cloud drawn.
        QCOMPARE(window->imageView()->image().size(), QSize(640, 480));
        const int points = window->cloudView()->renderer().displayedPointCount();
        qInfo("cloud view: %d points displayed", points);
        QVERIFY(points > 0);
        const QImage shot = window->grab().toImage();
        QCOMPARE(shot.size(), window->size());
        const QString path = test::screenshotPath("main_window_tracking.png");
        QVERIFY2(shot.save(path), qPrintable("could not write " + path));
    }
};

QTEST_MAIN(MainWindowTest)
#include "test_ui_main_window.moc"
