// Recording from the window, on the real window over the real-time simulated cell: the Record
// button records the live camera into a new folder in the layout --record writes (playback
// reads it back), shows the elapsed time, the frames and the size on disk, writes as it goes
// (session.json and every frame are on disk while it runs), and stops cleanly on STOP, on
// closing the window, and when the disk is full, with a message, while the robot loop runs on.
#include "drivers/playback/PlaybackCamera.h"
#include "ui/MainWindow.h"
#include "ui/ModeBar.h"
#include "ui/RecordControls.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPushButton>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include "CellWindowFixture.h"
#include "ScreenshotDir.h"
#include "tests/SanitizerScale.h"
#include <sys/resource.h>

#include <csignal>

using namespace vgr;

namespace {

QJsonObject sessionJson(const QString& dir) {
    QFile f(dir + "/session.json");
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

int pcdCount(const QString& dir) {
    return QDir(dir + "/frames").entryList({"*.pcd"}, QDir::Files).size();
}

int lineCount(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return -1;
    return f.readAll().count('\n');
}

// Every frame of the folder reads back through the playback driver.
QString playsBack(const QString& dir) {
    auto camera = PlaybackCamera::open(dir.toStdString());
    if (!camera) return QString::fromStdString(camera.error());
    for (std::size_t i = 0; i < camera.value()->frameCount(); ++i)
        if (auto f = camera.value()->readFrame(i); !f) return QString::fromStdString(f.error());
    return {};
}

bool waitUntil(test::CellWindowFixture& app, const std::function<bool()>& done, double s) {
    // A wait's upper bound on the real-time clock (never a figure the test judges), times
    // VGR_REAL_TIME_WAIT_SCALE: a sanitized cell renders several times slower.
    app.waitFor([&](const SessionSnapshot&) { return done(); }, s * test::realTimeScale());
    return done();
}

// The seconds of a status that starts "REC mm:ss", else -1.
int recordedSeconds(const QString& status) {
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("^REC (\\d\\d):(\\d\\d)")).match(status);
    return m.hasMatch() ? 60 * m.captured(1).toInt() + m.captured(2).toInt() : -1;
}

}  // namespace

class WindowRecordingTest : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir scratch;

  private slots:
    void recordButtonRecordsUntilStop() {
        test::CellWindowFixture app("sim:paper-tracking");
        QVERIFY2(app.ok(), app.error().c_str());
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        const QString parent = scratch.filePath("stop");
        QVERIFY(QDir().mkpath(parent));
        app.store().setValue("recording/folder", parent);
        ui::RecordControls* record = app.window().recordControls();
        QTest::mouseClick(record->recordButton(), Qt::LeftButton);
        QVERIFY(record->recording());
        const QString dir = record->lastFolder();
        QVERIFY2(dir.startsWith(parent + "/recording-"), qPrintable(dir));

        // Written as it goes: while recording, session.json (not complete) and the frames so
        // far are on disk, one telemetry line per frame.
        QVERIFY(waitUntil(
            app, [&] { return pcdCount(dir) >= 20; }, 8.0));
        const QJsonObject running = sessionJson(dir);
        QCOMPARE(running.value("complete").toBool(true), false);
        QCOMPARE(running.value("mode").toString(), QString("window"));
        const int onDisk = pcdCount(dir);
        const int lines = lineCount(dir + "/telemetry.jsonl");
        QVERIFY2(std::abs(lines - onDisk) <= 1,
                 qPrintable(QString("%1 lines, %2 frames").arg(lines).arg(onDisk)));
        app.window().refresh();
        const QString shown = record->statusText();
        qInfo("while recording: %s", qPrintable(shown));
        app.window().grab().save(test::screenshotPath("app_recording.png"));
        // 20 frames of a 30 frames/s camera take under 10 s (REC 00:0x): a wall-clock speed,
        // so the bound is times the sanitizer's factor (a sanitized cell renders slower).
        const int shownS = recordedSeconds(shown);
        QVERIFY2(shownS >= 0 && shownS < 10 * test::realTimeScale(), qPrintable(shown));
        QVERIFY2(shown.contains(" · frames: ") && shown.contains("MiB"), qPrintable(shown));

        QTest::mouseClick(app.window().modeBar()->stopButton(), Qt::LeftButton);
        QVERIFY(waitUntil(
            app, [&] { return !record->recording(); }, 2.0));
        const RecordingProgress done = app.recorder().recordingProgress();
        const QJsonObject closed = sessionJson(dir);
        qInfo(
            "stopped: %d frames (%d skipped), %.1f MB in %.1f s; session.json frames %d, fps %.1f",
            done.frames, done.framesSkipped, done.bytes / 1e6, done.elapsedS,
            closed.value("frames").toInt(),
            closed.value("camera").toObject().value("fps").toDouble());
        QVERIFY(closed.value("complete").toBool());
        QCOMPARE(closed.value("frames").toInt(), done.frames);
        QCOMPARE(pcdCount(dir), done.frames);
        QVERIFY(done.stoppedBecause.empty());
        // The rate the frames were captured at (30 frames/s asked): a wall-clock speed.
        QVERIFY(closed.value("camera").toObject().value("fps").toDouble() >
                5.0 / test::realTimeScale());
        QCOMPARE(playsBack(dir), QString());
        app.window().refresh();
        QVERIFY2(record->statusText().startsWith("Recorded "), qPrintable(record->statusText()));
        QVERIFY2(app.window().hint().startsWith("Recording finished"),
                 qPrintable(app.window().hint()));
    }

    void closingTheWindowClosesTheRecording() {
        const QString parent = scratch.filePath("close");
        QVERIFY(QDir().mkpath(parent));
        QString dir;
        {
            test::CellWindowFixture app("sim:paper-tracking");
            QVERIFY2(app.ok(), app.error().c_str());
            QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
            QVERIFY(app.window().recordControls()->startUnder(parent));
            dir = app.window().recordControls()->lastFolder();
            QVERIFY(waitUntil(
                app, [&] { return pcdCount(dir) >= 5; }, 8.0));
            app.window().close();
        }  // the fixture, as the app does, lets the recorder finish before the cell stops
        const QJsonObject closed = sessionJson(dir);
        QVERIFY(closed.value("complete").toBool());
        QCOMPARE(closed.value("frames").toInt(), pcdCount(dir));
        QCOMPARE(playsBack(dir), QString());
    }

    void fullDiskStopsTheRecordingWithAMessage_data() {
        QTest::addColumn<QString>("how");
        QTest::newRow("disk nearly full") << "reserve";
        QTest::newRow("write fails") << "fsize";
    }

    void fullDiskStopsTheRecordingWithAMessage() {
        QFETCH(QString, how);
        test::CellWindowFixture app("sim:paper-tracking");
        QVERIFY2(app.ok(), app.error().c_str());
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        const QString parent = scratch.filePath("full-" + how);
        QVERIFY(QDir().mkpath(parent));
        rlimit before{};
        if (how == "reserve") {
            // The disk as it is, less 20 MB: "full" after about five 3.7 MB frames.
            const auto space = std::filesystem::space(parent.toStdString());
            app.recorder().setKeepFreeBytes(space.available - 20'000'000);
        } else {
            // Files may not grow past 1 MB: the first frame's cloud (3.7 MB) cannot be written,
            // as on a full disk. SIGXFSZ is ignored so that the write fails instead.
            std::signal(SIGXFSZ, SIG_IGN);
            getrlimit(RLIMIT_FSIZE, &before);
            rlimit small = before;
            small.rlim_cur = 1'000'000;
            setrlimit(RLIMIT_FSIZE, &small);
        }
        const double rateBefore = app.session().snapshot()->stats.controlRateHz;
        QVERIFY(app.window().recordControls()->startUnder(parent));
        const QString dir = app.window().recordControls()->lastFolder();
        const bool stopped = waitUntil(
            app, [&] { return !app.window().recordControls()->recording(); }, 8.0);
        if (how == "fsize") setrlimit(RLIMIT_FSIZE, &before);
        QVERIFY(stopped);
        app.window().refresh();
        const RecordingProgress p = app.recorder().recordingProgress();
        qInfo("%s: stopped after %d frames: %s; shown: %s; hint: %s", qPrintable(how), p.frames,
              p.stoppedBecause.c_str(), qPrintable(app.window().recordControls()->statusText()),
              qPrintable(app.window().hint()));
        QVERIFY(!p.stoppedBecause.empty());
        if (how == "reserve") {
            QVERIFY2(p.stoppedBecause.find("the disk is nearly full") != std::string::npos,
                     p.stoppedBecause.c_str());
            // 4 frames of 3.9 MB in the runs measured; fewer when other programs fill the same
            // disk meanwhile, never more than the 20 MB allow.
            QVERIFY(p.frames <= 6);
        } else {
            QVERIFY2(p.stoppedBecause.find(".pcd") != std::string::npos, p.stoppedBecause.c_str());
            QCOMPARE(p.frames, 0);
        }
        QVERIFY2(app.window().hint().startsWith("Recording stopped: "),
                 qPrintable(app.window().hint()));
        QVERIFY(app.window().recordControls()->statusText().startsWith("Stopped: "));
        // The recording was closed: what was written plays back.
        QCOMPARE(sessionJson(dir).value("complete").toBool(), true);
        QCOMPARE(sessionJson(dir).value("frames").toInt(), p.frames);
        // The robot loop never depended on it: it still ticks at its rate.
        app.pump(0.5);
        const auto after = app.session().snapshot();
        qInfo("control loop %.0f Hz before, %.0f Hz after", rateBefore, after->stats.controlRateHz);
        QVERIFY(after->stats.controlRateHz > 80.0);
        QVERIFY(after->mode != OperatorMode::Fault);
    }
};

QTEST_MAIN(WindowRecordingTest)
#include "test_app_window_recording.moc"
