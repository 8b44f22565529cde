// Tracking on the whole application: the operator clicks the plate in the image view of the
// real window on the real-time simulated cell; the cell's robot follows it. STOP (the button,
// Esc, Space) halts the robot: tracking ends at once and the robot decelerates to rest.
#include "ui/ImageView.h"
#include "ui/ModeBar.h"

#include <QPushButton>
#include <QTest>

#include "CellWindowFixture.h"
#include "ScreenshotDir.h"

#include <cmath>

using namespace vgr;

namespace {

// Horizontal distance (base x, y) from the camera to the target: what tracking drives to zero.
double lateralOffsetMm(test::CellWindowFixture& app) {
    const Eigen::Vector3d d = app.trackTargetInBase() - app.cameraInBase();
    return std::hypot(d.x(), d.y());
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
        test::CellWindowFixture app("sim:paper-tracking");
        QVERIFY2(app.ok(), app.error().c_str());
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        app.pump(0.2);  // the image is on screen
        const Eigen::Vector3d cameraBefore = app.cameraInBase();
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
        const double offsetAfter = lateralOffsetMm(app);
        qInfo("camera moved %.1f mm; lateral offset to the plate %.1f mm -> %.1f mm", moved,
              offsetBefore, offsetAfter);
        QVERIFY2(moved > 20.0, "the robot should have moved to follow the plate");
        // Followed: the camera sits over the moving plate, within 5 cm (3-35 mm seen).
        QVERIFY(offsetAfter < 50.0);
        QVERIFY(offsetAfter < offsetBefore || offsetBefore < 50.0);

        // The lock holds while the plate keeps moving.
        app.pump(2.5);
        const auto later = app.session().snapshot();
        qInfo("after 4 s: %s, %s; lateral offset %.1f mm", toString(later->mode),
              later->statusText.c_str(), lateralOffsetMm(app));
        // Past the turntable plates that hide it in part near t = 2.5 s: still the target, centred.
        QVERIFY(later->mode == OperatorMode::Tracking && lateralOffsetMm(app) < 20.0);
    }

    void stopHaltsTheRobot_data() {
        QTest::addColumn<QString>("how");
        QTest::newRow("button") << "button";
        QTest::newRow("Esc") << "Esc";
        QTest::newRow("Space") << "Space";
    }

    void stopHaltsTheRobot() {
        QFETCH(QString, how);
        test::CellWindowFixture app("sim:paper-tracking");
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
