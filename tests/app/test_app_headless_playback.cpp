// --headless --driver playback:DIR --mode watch: perception over a recording made with
// --record, with each frame's status and timing in the report; damaged frames are named with
// their file and what is wrong, and the run goes on; a --driver headless cannot use is refused.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "HeadlessRun.h"

using vgr::test::at;
using vgr::test::runHeadless;

namespace {

// A one-second recording of the paper scene, the camera still: 30 frames.
bool record(const QString& dir) {
    QProcess p;
    p.start(VGR_OPERATOR_EXE, {"--headless", "--scenario", "paper-tracking", "--mode", "watch",
                               "--duration", "1", "--record", dir});
    return p.waitForFinished(120000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
}

QStringList framesOf(const QString& dir) {
    return QDir(dir + "/frames").entryList({"*.pcd"}, QDir::Files, QDir::Name);
}

}  // namespace

class HeadlessPlaybackTest : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir scratch;
    QString recording;

  private slots:
    void initTestCase() {
        recording = scratch.filePath("rec");
        QVERIFY2(record(recording), "--record failed");
        QCOMPARE(framesOf(recording).size(), 30);
    }

    void perceptionRunsOnEveryFrameOfTheRecording() {
        const auto run = runHeadless(
            {"--driver", "playback:" + recording, "--mode", "watch", "--select", "320,240"});
        QVERIFY2(run.exitCode == 0, qPrintable(run.stderrText));
        QCOMPARE(at(run.report, "frames"), 30.0);
        QCOMPARE(at(run.report, "damaged_frames"), 0.0);
        QCOMPARE(run.report.value("clock").toString(), QString("playback"));
        QVERIFY(run.report.value("selected").toBool());
        const QJsonArray frames = run.report.value("per_frame").toArray();
        QCOMPARE(frames.size(), 30);
        int locked = 0;
        for (const auto& f : frames) {
            const QJsonObject o = f.toObject();
            QVERIFY(o.contains("status") && o.contains("read_ms") && o.contains("file"));
            if (o.value("status").toString() == "locked") {
                ++locked;
                QVERIFY(o.contains("perception_ms") && o.contains("position_mm"));
            }
        }
        // The still camera sees the plate, moving at 100 mm/s, in every frame of the second.
        qInfo("locked in %d of 30 frames; perception median %.2f ms, read median %.2f ms", locked,
              at(run.report, "perception_ms.median"), at(run.report, "read_ms.median"));
        QCOMPARE(locked, 30);
        QCOMPARE(at(run.report, "perception_ms.samples"), 30.0);
        QVERIFY(at(run.report, "perception_ms.median") > 0.0);
    }

    void damagedFramesAreNamedAndSkipped() {
        QTemporaryDir copyDir;
        const QString copy = copyDir.filePath("rec");
        QVERIFY(QDir().mkpath(copy + "/frames"));
        QVERIFY(QFile::copy(recording + "/session.json", copy + "/session.json"));
        const QStringList pcds = framesOf(recording);
        for (const QString& name : QDir(recording + "/frames").entryList(QDir::Files))
            QVERIFY(QFile::copy(recording + "/frames/" + name, copy + "/frames/" + name));
        // Frame 5 cut short, as a crash mid-write leaves it; frame 9 not a PCD at all.
        QFile truncated(copy + "/frames/" + pcds[5]);
        QVERIFY(truncated.resize(truncated.size() / 2));
        QFile garbage(copy + "/frames/" + pcds[9]);
        QVERIFY(garbage.open(QIODevice::WriteOnly | QIODevice::Truncate));
        garbage.write("this is not a point cloud\n");
        garbage.close();

        const auto run =
            runHeadless({"--driver", "playback:" + copy, "--mode", "watch", "--select", "320,240"});
        QCOMPARE(run.exitCode, 1);  // ran, but not every frame could be used
        QCOMPARE(at(run.report, "damaged_frames"), 2.0);
        QCOMPARE(at(run.report, "good_frames"), 28.0);
        const QJsonArray frames = run.report.value("per_frame").toArray();
        QCOMPARE(frames.size(), 30);
        for (int i : {5, 9}) {
            const QJsonObject o = frames[i].toObject();
            QCOMPARE(o.value("status").toString(), QString("damaged"));
            QVERIFY2(o.value("problem").toString().contains(pcds[i]),
                     qPrintable(o.value("problem").toString()));
            QVERIFY2(run.stderrText.contains(pcds[i]), qPrintable(run.stderrText));
        }
        QVERIFY2(frames[5].toObject().value("problem").toString().contains("truncated"),
                 qPrintable(frames[5].toObject().value("problem").toString()));
        // The frames after a damaged one are perceived again.
        QCOMPARE(frames[6].toObject().value("status").toString(), QString("locked"));
        QCOMPARE(frames[10].toObject().value("status").toString(), QString("locked"));
    }

    void driversHeadlessCannotUseAreRefused_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("says");
        QTest::newRow("egm as a camera") << QStringList{"--driver", "egm:127.0.0.1:6510"}
                                         << "a headless run takes sim, sim:SCENE or playback:DIR";
        QTest::newRow("unknown scheme")
            << QStringList{"--driver", "v4l2:/dev/video0"} << "--driver 'v4l2:/dev/video0'";
        QTest::newRow("playback in track mode")
            << QStringList{"--driver", "playback:REC", "--mode", "track"}
            << "a recording cannot move a robot";
        QTest::newRow("playback with a scene")
            << QStringList{"--driver", "playback:REC", "--scenario", "paper-tracking"}
            << "a playback has no scene";
        QTest::newRow("two scenes")
            << QStringList{"--driver", "sim:contour-car", "--scenario", "paper-tracking"}
            << "both name the scene";
    }

    void driversHeadlessCannotUseAreRefused() {
        QFETCH(QStringList, args);
        QFETCH(QString, says);
        args.replaceInStrings("REC", recording);
        const auto run = runHeadless(args, 60000);
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.stderrText.contains(says), qPrintable(run.stderrText));
    }

    void missingRecordingIsADriverFailure() {
        const auto run =
            runHeadless({"--driver", "playback:" + scratch.filePath("none"), "--mode", "watch"});
        QCOMPARE(run.exitCode, 3);
        QVERIFY2(run.stderrText.contains("session.json"), qPrintable(run.stderrText));
    }

    void simDriverIsHonoured() {
        QProcess p;
        p.start(VGR_OPERATOR_EXE, {"--headless", "--driver", "sim:contour-car", "--mode", "watch",
                                   "--duration", "0.2"});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        QVERIFY2(out.startsWith("contour-car:"), qPrintable(out));
    }
};

QTEST_GUILESS_MAIN(HeadlessPlaybackTest)
#include "test_app_headless_playback.moc"
