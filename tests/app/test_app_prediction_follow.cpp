// The full-hide policy as the operator sees it, on the whole application on the simulated clock:
// a turntable plate is clicked in the real window, the identical plate on the bridge hides it in
// full once a turn, and the robot follows the track's prediction for at most the configured
// 0.5 s. While it does, the mode bar says so and the image view draws where the target is
// predicted; afterwards the target is tracked again, never lost.
#include "app/ScenarioSetup.h"
#include "ui/ImageView.h"
#include "ui/ModeBar.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include "CellWindowFixture.h"
#include "ScreenshotDir.h"

#include <cmath>

using namespace vgr;

namespace {

constexpr const char* kPlate = "turntable-a";
constexpr const char* kFollowing = "following the prediction";

// True when no object nearer the camera than the plate lies within `clearPx` of it in the image:
// an operator clicks a plate that is in the clear.
bool plateInTheClear(test::CellWindowFixture& app, double clearPx) {
    const auto plate = app.pixelOf(app.objectInBase(kPlate));
    if (!plate) return false;
    const double plateZ = app.inCameraFrame(app.objectInBase(kPlate)).z();
    for (const char* other : {"bridge", "stand-high", "turntable-b", "stand-low"}) {
        const Eigen::Vector3d p = app.objectInBase(other);
        if (app.inCameraFrame(p).z() >= plateZ - 10.0) continue;  // not nearer the camera
        const auto px = app.pixelOf(p);
        if (px && std::hypot(px->x() - plate->x(), px->y() - plate->y()) < clearPx) return false;
    }
    return true;
}

// The paper scene with the tool jogged over the turntable plate at the start, as `--target
// turntable-a` jogs it (app::loadScenario), written as a scene file the window opens.
QString sceneOverThePlate(const QTemporaryDir& dir) {
    app::AppOptions options;
    options.scenario = "paper-tracking";
    options.targetName = kPlate;
    const auto scene = app::loadScenario(options);
    QFile builtin(QStringLiteral(VGR_SCENES_DIR "/paper-tracking.json"));
    if (!scene || !builtin.open(QIODevice::ReadOnly)) return {};
    QJsonObject root = QJsonDocument::fromJson(builtin.readAll()).object();
    QJsonObject robot = root["robot"].toObject();
    QJsonObject tool = robot["initial_tool"].toObject();
    const Eigen::Vector3d p = scene.value().robot.initialToolInBase.translation();
    tool["position_mm"] = QJsonArray{p.x(), p.y(), p.z()};
    robot["initial_tool"] = tool;
    root["robot"] = robot;
    const QString path = dir.filePath("over-the-turntable.json");
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(QJsonDocument(root).toJson()) < 0) return {};
    return path;
}

bool following(const SessionSnapshot& s) {
    return s.mode == OperatorMode::Tracking && s.statusText.find(kFollowing) != std::string::npos;
}

}  // namespace

class AppPredictionFollowTest : public QObject {
    Q_OBJECT
  private slots:
    void aFullHideIsFollowedOnThePredictionAndShown() {
        QTemporaryDir dir;
        const QString scene = sceneOverThePlate(dir);
        QVERIFY(!scene.isEmpty());
        test::CellWindowFixture app("sim:" + scene.toStdString(), true,
                                    test::CellWindowFixture::Clock::Simulated);
        QVERIFY2(app.ok(), app.error().c_str());
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        // At 772 mm a 120 x 100 mm plate's half diagonal is about 100 px: 250 px leaves both
        // plates' outlines apart.
        const double start = app.now();
        while (!plateInTheClear(app, 250.0) && app.now() - start < 6.0) app.pump(0.05);
        QVERIFY2(plateInTheClear(app, 250.0), "the turntable plate never came clear to click");
        ui::ImageView* view = app.window().imageView();
        const QPoint at =
            view->imageToWidget(QPointF(*app.pixelOf(app.objectInBase(kPlate)))).toPoint();
        QTest::mouseClick(view, Qt::LeftButton, {}, at);
        const auto tracking = app.waitFor(
            [](const SessionSnapshot& s) { return s.mode == OperatorMode::Tracking; }, 5.0);
        QVERIFY2(tracking && tracking->mode == OperatorMode::Tracking,
                 tracking ? tracking->statusText.c_str() : "no snapshot");

        // The bridge plate passes over it once a turn (about every 4 s).
        const auto hidden = app.waitFor(following, 10.0);
        QVERIFY2(hidden && following(*hidden), hidden ? hidden->statusText.c_str() : "no snapshot");
        const double followFrom = app.now();
        app.window().refresh();
        const QString state = app.window().modeBar()->stateText();
        const bool predictionDrawn = view->overlay().predicted.has_value();
        app.window().grab().save(test::screenshotPath("app_following_prediction.png"));
        qInfo("following: \"%s\"; prediction drawn %d", qPrintable(state), predictionDrawn);
        QVERIFY2(state.contains(QString::fromLatin1(kFollowing)), qPrintable(state));
        QVERIFY(predictionDrawn);

        // At most the configured 0.5 s on the prediction (one 30 fps frame and one snapshot
        // beside it), then held or measured again; and the plate is still the one tracked.
        const auto after = app.waitFor([](const SessionSnapshot& s) { return !following(s); }, 2.0);
        QVERIFY(after && !following(*after));
        const double followedS = app.now() - followFrom;
        qInfo("followed the prediction for %.2f s; then \"%s\"", followedS,
              after->statusText.c_str());
        QVERIFY(followedS <= 0.5 + 0.1);
        app.pump(1.5);
        const auto later = app.session().snapshot();
        QVERIFY2(later->mode == OperatorMode::Tracking, later->statusText.c_str());
        QVERIFY(later->observation && later->observation->measured());
        const Eigen::Vector3d truth = app.inCameraFrame(app.objectInBase(kPlate));
        const double offMm = (later->observation->pose.translation() - truth).head<2>().norm();
        qInfo("1.5 s later: %s, measured %.1f mm from the plate", later->statusText.c_str(), offMm);
        QVERIFY(offMm < 10.0);
    }
};

QTEST_MAIN(AppPredictionFollowTest)
#include "test_app_prediction_follow.moc"
