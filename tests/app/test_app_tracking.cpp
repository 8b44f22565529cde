// Tracking on the whole application: the operator clicks the plate in the image view of the
// real window on the simulated cell, on the simulated clock (so a busy machine slows the cell
// instead of changing the figures); the cell's robot follows it. STOP (the button,
// Esc, Space) halts the robot: tracking ends at once and the robot decelerates to rest.
#include "ui/ImageView.h"
#include "ui/ModeBar.h"

#include <QPushButton>
#include <QTest>

#include "CellWindowFixture.h"
#include "ScreenshotDir.h"

#include <algorithm>
#include <cmath>

using namespace vgr;

namespace {

// The target's distance across the optical axis from where tracking holds it (the stereo
// centre line): what tracking drives to zero.
double lateralOffsetMm(test::CellWindowFixture& app) {
    const Eigen::Vector3d t = app.inCameraFrame(app.trackTargetInBase());
    return std::hypot(t.x() - app.trackingCentreXMm(), t.y());
}

double speedMmS(const SessionSnapshot& s) { return s.robot.toolVelocity.head<3>().norm(); }

// Clicks the default target where it is now, through the image view, as an operator would.
bool clickTarget(test::CellWindowFixture& app) {
    const auto px = app.pixelOf(app.trackTargetInBase());
    if (!px) return false;
    ui::ImageView* view = app.window().imageView();
    const QPoint at = view->imageToWidget(QPointF(*px)).toPoint();
    if (!view->rect().contains(at)) return false;
    QTest::mouseClick(view, Qt::LeftButton, {}, at);
    return true;
}

}  // namespace

class AppTrackingTest : public QObject {
    Q_OBJECT
  private slots:
    void clickOnTargetLocksAndTheRobotFollows() {
        test::CellWindowFixture app("sim:paper-tracking", true,
                                    test::CellWindowFixture::Clock::Simulated);
        QVERIFY2(app.ok(), app.error().c_str());
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        app.pump(0.2);  // the image is on screen
        const Eigen::Vector3d cameraBefore = app.cameraInBase();
        const Eigen::Vector3d plateBefore = app.trackTargetInBase();
        const double offsetBefore = lateralOffsetMm(app);
        QVERIFY2(clickTarget(app), "the default target is not in the image");

        const auto tracking = app.waitFor(
            [](const SessionSnapshot& s) { return s.mode == OperatorMode::Tracking; }, 5.0);
        QVERIFY2(tracking && tracking->mode == OperatorMode::Tracking,
                 tracking ? tracking->statusText.c_str() : "no snapshot");
        app.pump(1.5);
        const auto now = app.session().snapshot();
        QVERIFY2(now->mode == OperatorMode::Tracking,
                 qPrintable(QStringLiteral("%1: %2").arg(toString(now->mode),
                                                         QString::fromStdString(now->statusText))));
        app.window().refresh();
        QVERIFY2(
            app.window().modeBar()->stateText().startsWith(ui::modeLabel(OperatorMode::Tracking)),
            qPrintable(app.window().modeBar()->stateText()));
        app.window().grab().save(test::screenshotPath("app_tracking.png"));

        const double moved = (app.cameraInBase() - cameraBefore).norm();
        const double plateMoved = (app.trackTargetInBase() - plateBefore).norm();
        const double offsetAfter = lateralOffsetMm(app);
        // The camera over the plate 1.5 s after the click, from some 25-75 mm off: 0.8-3.2 mm
        // in runs at load 2 to 10 (the click lands at a simulated time that varies with the GUI
        // thread, so the plate is met at a different point of its loop).
        // A loop without the plate's motion lags it by 100 mm/s times the delay, 10 mm and
        // more.
        const double offsetBound = 4.0;
        qInfo(
            "plate moved %.1f mm, camera %.1f mm; lateral offset to the plate %.1f mm -> %.1f mm "
            "(bound %.1f mm)",
            plateMoved, moved, offsetBefore, offsetAfter, offsetBound);
        // The plate went well away from where it was clicked (100 mm/s for about 1.5 s), and the
        // camera went with it.
        QVERIFY(plateMoved > 100.0);
        QVERIFY2(moved > 0.8 * plateMoved, "the robot should have moved to follow the plate");
        QVERIFY(offsetAfter < offsetBound);

        // The lock holds while the plate keeps moving.
        app.pump(2.5);
        const auto later = app.session().snapshot();
        const double offsetLater = lateralOffsetMm(app);
        qInfo("after 4 s: %s, %s; lateral offset %.1f mm", toString(later->mode),
              later->statusText.c_str(), offsetLater);
        // Past the turntable plates that hide it in part near t = 2.5 s: still the target, and
        // centred: 0.2-0.7 mm in three runs at load 8, 0.3-2.2 mm in three at load 2 (the click
        // lands at a simulated time that varies with the GUI thread, so the plate is met at a
        // slightly different point of its loop).
        QVERIFY(later->mode == OperatorMode::Tracking);
        QVERIFY(offsetLater < 3.0);
    }

    void stopHaltsTheRobot_data() {
        QTest::addColumn<QString>("how");
        QTest::newRow("button") << "button";
        QTest::newRow("Esc") << "Esc";
        QTest::newRow("Space") << "Space";
    }

    void stopHaltsTheRobot() {
        QFETCH(QString, how);
        test::CellWindowFixture app("sim:paper-tracking", true,
                                    test::CellWindowFixture::Clock::Simulated);
        QVERIFY2(app.ok(), app.error().c_str());
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        app.pump(0.2);
        QVERIFY(clickTarget(app));
        // Wait until the robot really moves (it follows the plate's motion).
        const auto moving = app.waitFor(
            [](const SessionSnapshot& s) {
                return s.mode == OperatorMode::Tracking && speedMmS(s) > 10.0;
            },
            6.0);
        QVERIFY2(moving && moving->mode == OperatorMode::Tracking && speedMmS(*moving) > 10.0,
                 "the robot never moved fast enough to test a stop");

        const double speedAtStop = speedMmS(*app.session().snapshot());
        if (how == "button")
            QTest::mouseClick(app.window().modeBar()->stopButton(), Qt::LeftButton);
        else
            QTest::keyClick(&app.window(), how == "Esc" ? Qt::Key_Escape : Qt::Key_Space);
        // Tracking ends within one control period (10 ms) plus one snapshot.
        const auto stopped = app.waitFor(
            [](const SessionSnapshot& s) { return s.mode != OperatorMode::Tracking; }, 0.1);
        QVERIFY2(stopped && stopped->mode != OperatorMode::Tracking,
                 "still tracking 100 ms after STOP");
        const Eigen::Vector3d cameraAtStop = app.cameraInBase();
        // Then the robot decelerates to rest and stays there although the plate moves on.
        const auto atRest =
            app.waitFor([](const SessionSnapshot& s) { return speedMmS(s) < 1.0; }, 1.0);
        QVERIFY2(atRest && speedMmS(*atRest) < 1.0, "the robot did not come to rest within 1 s");
        app.pump(0.5);
        const double drift = (app.cameraInBase() - cameraAtStop).norm();
        qInfo("%s: %.1f mm/s at STOP, at rest after; %.1f mm travelled after STOP", qPrintable(how),
              speedAtStop, drift);
        QVERIFY(drift < std::max(5.0, 0.2 * speedAtStop));
        QCOMPARE(app.session().snapshot()->mode, OperatorMode::Idle);
    }
};

QTEST_MAIN(AppTrackingTest)
#include "test_app_tracking.moc"
