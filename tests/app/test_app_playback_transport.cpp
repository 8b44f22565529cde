// The transport bar of a playback cell, on the real window with real clicks: pause, step a
// frame forward and back, the position slider, the speed (0.25× against as fast as possible),
// a damaged frame reported by its file and what is wrong while playback goes on to the next
// good frame, and perception on the played frames (a click on the paused image selects the
// plate; stepping on tracks it).
#include "core/perception/TargetObservation.h"
#include "ui/ImageView.h"
#include "ui/MainWindow.h"
#include "ui/ModeBar.h"
#include "ui/PlaybackBar.h"

#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include "CellWindowFixture.h"
#include "ScreenshotDir.h"
#include "tests/SanitizerScale.h"

using namespace vgr;

namespace {

PlaybackState stateOf(test::CellWindowFixture& app) {
    return app.cellSession().playback()->playbackState();
}

bool waitUntil(test::CellWindowFixture& app, const std::function<bool()>& done, double s) {
    // An upper bound on the real-time clock, times the sanitizer's factor: never a figure.
    app.waitFor([&](const SessionSnapshot&) { return done(); }, s * test::realTimeScale());
    return done();
}

// Frames shown per second while playing at the speed chosen in the bar's box.
double playedRate(test::CellWindowFixture& app, int speedItem, double seconds) {
    ui::PlaybackBar* bar = app.window().playbackBar();
    bar->speedBox()->setCurrentIndex(speedItem);
    if (!stateOf(app).playing) QTest::mouseClick(bar->playButton(), Qt::LeftButton);
    app.pump(0.3);
    const auto before = stateOf(app).framesPublished;
    QElapsedTimer t;
    t.start();
    app.pump(seconds);
    return double(stateOf(app).framesPublished - before) / (t.elapsed() / 1000.0);
}

}  // namespace

class PlaybackTransportTest : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir scratch;
    QString recording;
    QStringList frames;

  private slots:
    void initTestCase() {
        recording = scratch.filePath("rec");
        QProcess p;
        p.start(VGR_OPERATOR_EXE, {"--headless", "--scenario", "paper-tracking", "--mode", "watch",
                                   "--duration", "1", "--record", recording});
        QVERIFY(p.waitForFinished(120000) && p.exitCode() == 0);
        frames = QDir(recording + "/frames").entryList({"*.pcd"}, QDir::Files, QDir::Name);
        QCOMPARE(frames.size(), 30);
        // Frame 10 cut short, as a crash mid-write would leave it.
        QFile cut(recording + "/frames/" + frames[10]);
        QVERIFY(cut.resize(cut.size() / 3));
    }

    void transportBarSteersThePlayback() {
        test::CellWindowFixture app(("playback:" + recording).toStdString(), false);
        QVERIFY2(app.ok(), app.error().c_str());
        ui::PlaybackBar* bar = app.window().playbackBar();
        QVERIFY(bar->isVisible());
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));

        // Pause: the shown frame stays.
        QTest::mouseClick(bar->playButton(), Qt::LeftButton);
        QVERIFY(!stateOf(app).playing);
        app.pump(0.3);
        const std::size_t paused = stateOf(app).index;
        app.pump(0.4);
        QCOMPARE(stateOf(app).index, paused);

        // The slider: Home goes to the first frame, the arrow keys move one frame.
        bar->positionSlider()->setFocus();
        QTest::keyClick(bar->positionSlider(), Qt::Key_Home);
        QVERIFY(waitUntil(
            app, [&] { return stateOf(app).index == 0; }, 2.0));
        QTest::keyClick(bar->positionSlider(), Qt::Key_Right);
        QVERIFY(waitUntil(
            app, [&] { return stateOf(app).index == 1; }, 2.0));

        // Step forward and back.
        QTest::mouseClick(bar->stepForwardButton(), Qt::LeftButton);
        QVERIFY(waitUntil(
            app, [&] { return stateOf(app).index == 2; }, 2.0));
        QTest::mouseClick(bar->stepBackButton(), Qt::LeftButton);
        QVERIFY(waitUntil(
            app, [&] { return stateOf(app).index == 1; }, 2.0));
        app.window().refresh();
        QVERIFY2(bar->positionText().startsWith("Frame 2 of 30 · " + frames[1]),
                 qPrintable(bar->positionText()));
        QCOMPARE(bar->positionSlider()->value(), 1);

        // Past the damaged frame 10: it is named with what is wrong, and the next good frame
        // (11) is shown.
        QTest::keyClick(bar->positionSlider(), Qt::Key_Home);
        for (int i = 0; i < 9; ++i) QTest::keyClick(bar->positionSlider(), Qt::Key_Right);
        QVERIFY(waitUntil(
            app, [&] { return stateOf(app).index == 9; }, 3.0));
        QTest::mouseClick(bar->stepForwardButton(), Qt::LeftButton);
        QVERIFY(waitUntil(
            app, [&] { return stateOf(app).index == 11; }, 2.0));
        app.window().refresh();
        qInfo("damaged: %s", qPrintable(bar->problemText()));
        QVERIFY2(bar->problemText().contains(frames[10]), qPrintable(bar->problemText()));
        QVERIFY2(bar->problemText().contains("truncated"), qPrintable(bar->problemText()));
        QVERIFY2(app.window().hint().contains(frames[10]), qPrintable(app.window().hint()));
        app.window().grab().save(test::screenshotPath("app_playback_damaged_frame.png"));

        // Speed: as fast as frames can be read against a quarter of the recorded 30 fps.
        const double quarter = playedRate(app, 0, 2.0);
        const double fastest = playedRate(app, 5, 2.0);
        qInfo("0.25x: %.1f frames/s, as fast as possible: %.1f frames/s", quarter, fastest);
        // 7.5 asked: never faster (the pacing), and not much slower where frames are read fast
        // enough; how fast they are read is a wall-clock speed, so that bound is divided by the
        // sanitizer's factor (a sanitized build reads and decodes several times slower).
        QVERIFY(quarter > 5.0 / test::realTimeScale() && quarter < 9.0);
        // Unpaced, it plays faster than the paced quarter speed where frames are read faster
        // than that: the same wall-clock speed, so divided by the factor too (a sanitized build
        // reads fewer frames a second than the quarter speed asks, and then plays both alike).
        QVERIFY(fastest > 1.3 * quarter / test::realTimeScale());
    }

    void perceptionRunsOnThePlayedFrames() {
        test::CellWindowFixture app(("playback:" + recording).toStdString(), false);
        QVERIFY2(app.ok(), app.error().c_str());
        ui::PlaybackBar* bar = app.window().playbackBar();
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        QTest::mouseClick(bar->playButton(), Qt::LeftButton);  // pause
        bar->positionSlider()->setFocus();
        QTest::keyClick(bar->positionSlider(), Qt::Key_Home);
        QVERIFY(waitUntil(
            app, [&] { return stateOf(app).index == 0; }, 2.0));
        app.pump(0.3);
        // A recording moves no robot: select only, do not start tracking.
        app.window().modeBar()->setStartOnSelect(false);
        ui::ImageView* view = app.window().imageView();
        // The plate lies under the image centre at the start of the paper scene.
        QTest::mouseClick(view, Qt::LeftButton, {},
                          view->imageToWidget(QPointF(320.5, 240.5)).toPoint());
        for (int i = 0; i < 4; ++i) {
            QTest::mouseClick(bar->stepForwardButton(), Qt::LeftButton);
            app.pump(0.25);
        }
        const auto s = app.waitFor(
            [](const SessionSnapshot& s) {
                return s.observation && s.observation->status == TargetStatus::Locked;
            },
            3.0);
        QVERIFY(s && s->observation);
        qInfo("after 4 steps: %s (%s); hint: %s", toString(s->observation->status),
              s->observation->reason.c_str(), qPrintable(app.window().hint()));
        QCOMPARE(s->observation->status, TargetStatus::Locked);
        QVERIFY2(app.window().hint().contains("press Start"), qPrintable(app.window().hint()));
    }
};

QTEST_MAIN(PlaybackTransportTest)
#include "test_app_playback_transport.moc"
