// Cell files: the built-in cells load and configure the runtime exactly as their scenes did;
// every kind of problem is reported as FILE: PATH: problem; vgr-operator --cell exits as the
// README says; a saved cell reads back equal; a failed save leaves the old file as it was.

#include "app/CellConfiguration.h"
#include "app/CellFile.h"
#include "app/CellFileSave.h"
#include "drivers/sim/SimCell.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "HeadlessRun.h"
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <numbers>

using namespace vgr;
using namespace vgr::app;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void writeFile(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

std::optional<RobotCapabilities> simulatedArmOf(const std::string& sceneName) {
    auto scene = sim::loadScene(sceneName);
    if (!scene) return std::nullopt;
    sim::SimCell cell(scene.value(), 1);
    return cell.robot()->capabilities();
}

// A valid cell's text with one more line of JSON at the top level.
std::string cellWith(const std::string& extra) {
    return R"({"name": "test", "camera": {"uri": "sim:paper-tracking"},
               "robot": {"uri": "sim:paper-tracking"})" +
           (extra.empty() ? std::string() : ", " + extra) + "}";
}

QString problemsOf(const std::string& text) {
    const auto cell = parseCellFile(text, "my-cell.json", "");
    return cell ? QString("(accepted)") : QString::fromStdString(cell.error());
}

}  // namespace

class TestAppCellFile : public QObject {
    Q_OBJECT

  private slots:
    void builtinCellsLoadAndConfigureAsTheirScenesDid() {
        const auto names = builtinCellNames();
        QCOMPARE(names.size(), std::size_t(2));
        for (const std::string name : {"paper-tracking", "contour-car"}) {
            const auto cell = loadCell(name);
            QVERIFY2(cell.ok(), cell.error().c_str());
            QCOMPARE(cell->name, name);
            QCOMPARE(cell->cameraUri, "sim:" + name);
            QCOMPARE(cell->robotUri, "sim:" + name);
            QCOMPARE(cell->simulatedScene(), name);
            QVERIFY(!cell->cameraInTool());  // commanded in the camera frame
            QCOMPARE(cell->gainsProfile, std::string("default"));

            const auto arm = simulatedArmOf(name);
            QVERIFY(arm);
            const auto fromFile = makeCellConfiguration(AppOptions{}, cell.value(), arm);
            QVERIFY2(fromFile.ok(), fromFile.error().c_str());
            // The scene alone (--scenario NAME): the limits the simulated arm reports.
            const auto fromScene =
                makeCellConfiguration(AppOptions{}, cellFromDriverUri("sim:" + name), arm);
            QVERIFY2(fromScene.ok(), fromScene.error().c_str());
            const SafetyLimits& a = fromFile->limits;
            const SafetyLimits& b = fromScene->limits;
            // Bit for bit: the same figures from the same runs.
            QCOMPARE(a.workspaceMin, b.workspaceMin);
            QCOMPARE(a.workspaceMax, b.workspaceMax);
            QCOMPARE(a.maxLinearSpeed, b.maxLinearSpeed);
            QCOMPARE(a.maxAngularSpeed, b.maxAngularSpeed);
            QCOMPARE(a.maxLinearAcceleration, b.maxLinearAcceleration);
            QCOMPARE(a.maxAngularAcceleration, b.maxAngularAcceleration);
            QCOMPARE(a.maxLinearStepPerTick, b.maxLinearStepPerTick);
            QCOMPARE(a.maxAngularStepPerTick, b.maxAngularStepPerTick);
            QCOMPARE(a.observationHoldAgeS, b.observationHoldAgeS);
            QCOMPARE(a.robotStateStopAgeS, b.robotStateStopAgeS);
            QCOMPARE(a.predictionFollowMaxS, b.predictionFollowMaxS);
            QCOMPARE(fromFile->control.robotLatencyS, fromScene->control.robotLatencyS);
            QCOMPARE(fromFile->gains.axes[0].kp, fromScene->gains.axes[0].kp);
            QCOMPARE(a.maxLinearSpeed, 900.0);
            QCOMPARE(a.maxAngularSpeed, 0.9 * 170.0 * kDeg);
            QCOMPARE(a.maxLinearStepPerTick, 9.0);
            QCOMPARE(fromFile->control.robotLatencyS, 0.03);
        }
        QVERIFY(!loadCell("no-such-cell").ok());
    }

    void unknownKeyIsRefusedWithItsPath() {
        QCOMPARE(problemsOf(cellWith(R"("colour": "red")")),
                 QString("my-cell.json: colour: unknown key (known keys here: calibration, camera, "
                         "description, gains, limits, mount, name, perception, robot, "
                         "stereo_matcher, tool, watchdog)"));
        QCOMPARE(problemsOf(cellWith(R"("watchdog": {"robotStateHoldAge": 0.1})")),
                 QString("my-cell.json: watchdog.robotStateHoldAge: unknown key (known keys here: "
                         "observationHoldAgeS, observationStopAgeS, predictionFollowMaxS, "
                         "robotStateHoldAgeS, robotStateStopAgeS, targetLossHoldS, "
                         "targetLossStopAfterS)"));
        QCOMPARE(problemsOf(R"({"name": "c", "camera": {"uri": "sim:paper-tracking"},
                                "robot": {"uri": "sim:paper-tracking", "latncy_s": 0.02}})"),
                 QString("my-cell.json: robot.latncy_s: unknown key (known keys here: latency_s, "
                         "settings, uri)"));
        QVERIFY(problemsOf(cellWith(R"("stereo_matcher": {"blocksize": 5})"))
                    .startsWith("my-cell.json: stereo_matcher.blocksize: unknown key (known keys "
                                "here: P1, P2, algorithm, blockSize,"));
    }

    // The matcher block: read with its checks across fields, written back as read.
    void stereoMatcherBlockIsReadCheckedAndSaved() {
        QCOMPARE(problemsOf(cellWith(R"("stereo_matcher": {"numDisparities": 120,
                                                           "algorithm": "census"})")),
                 QString("my-cell.json: stereo_matcher.algorithm: unknown value 'census' "
                         "(expected one of: sgbm, hh, 3way, bm)\n"
                         "my-cell.json: stereo_matcher.numDisparities: out of range: must be a "
                         "positive multiple of 16 (got 120)"));
        const auto cell =
            parseCellFile(cellWith(R"("stereo_matcher": {"algorithm": "3way", "minDisparity": 64,
                                           "blockSize": 7, "P2": 2000})"),
                          "my-cell.json", "");
        QVERIFY2(cell.ok(), cell.ok() ? "" : cell.error().c_str());
        QVERIFY(cell->stereoMatcher.has_value());
        QVERIFY(cell->stereoMatcher->algorithm == stereo::MatcherAlgorithm::Sgbm3Way);
        QCOMPARE(cell->stereoMatcher->minDisparity, 64);
        QCOMPARE(cell->stereoMatcher->effectiveP1(), 8 * 7 * 7);
        QCOMPARE(cell->stereoMatcher->p2, 2000);
        const auto back = parseCellFile(cellFileToJson(cell.value()), "saved.json", "");
        QVERIFY(back.ok());
        QVERIFY(back->stereoMatcher == cell->stereoMatcher);
        QVERIFY(!parseCellFile(cellWith(""), "c.json", "")->stereoMatcher.has_value());
    }

    void wrongTypeIsReported() {
        QCOMPARE(problemsOf(cellWith(R"("limits": {"maxLinearSpeed": "fast"})")),
                 QString("my-cell.json: limits.maxLinearSpeed: wrong type: expected a number, got "
                         "a string"));
        QCOMPARE(problemsOf(cellWith(R"("mount": 3)")),
                 QString("my-cell.json: mount: wrong type: expected a hand-eye calibration file "
                         "name or an object with position_mm and rpy_deg, got a number"));
    }

    void outOfRangeIsReported() {
        QCOMPARE(
            problemsOf(cellWith(R"("watchdog": {"robotStateHoldAgeS": -1})")),
            QString("my-cell.json: watchdog.robotStateHoldAgeS: out of range: -1 must be > 0"));
        QCOMPARE(problemsOf(cellWith(R"("limits": {"workspace": {"min": [0, 0, 0],
                                                                 "max": [1, 0, 1]}})")),
                 QString("my-cell.json: limits.workspace.max[1]: out of range: must be greater "
                         "than limits.workspace.min[1]"));
        QCOMPARE(problemsOf(cellWith(R"("perception": {"windowSizePx": 4})")),
                 QString("my-cell.json: perception.windowSizePx: out of range: must be odd"));
    }

    void missingRequiredIsReported() {
        QCOMPARE(problemsOf(R"({"camera": {"uri": "sim:paper-tracking"},
                                "robot": {"uri": "sim:paper-tracking"}})"),
                 QString("my-cell.json: name: missing required field"));
        QCOMPARE(problemsOf(R"({"name": "c", "camera": {"uri": "sim:paper-tracking"}})"),
                 QString("my-cell.json: robot: missing required field"));
        QCOMPARE(problemsOf(cellWith(R"("gains": {"axes": {}})")).split('\n').first(),
                 QString("my-cell.json: gains.axes.x: missing required field"));
    }

    void everyProblemAtOnceAndAcrossFields() {
        const QString all = problemsOf(R"({"name": "c",
            "camera": {"uri": "sim:paper-tracking", "settings": {"fps": 30}},
            "robot": {"uri": "sim:contour-car"},
            "limits": {"maxAngularSpeed": 0},
            "watchdog": {"observationStopAgeS": 0.1}})");
        QCOMPARE(all, QString("my-cell.json: camera.settings.fps: unknown key (the simulated "
                              "camera takes no settings: its scene describes it)\n"
                              "my-cell.json: robot.uri: out of range: 'sim:contour-car' is not "
                              "the camera's scene (sim:paper-tracking)\n"
                              "my-cell.json: limits.maxAngularSpeed: out of range: 0 must be > 0\n"
                              "my-cell.json: watchdog.observationStopAgeS: out of range: must "
                              "not be below observationHoldAgeS"));
        QCOMPARE(problemsOf(R"({"name": "c", "camera": {"uri": "sim:paper-tracking"},
                                "robot": {"uri": "kuka:1"}})"),
                 QString("my-cell.json: robot.uri: unknown value 'kuka:1' (expected sim:SCENE "
                         "or egm:HOST:PORT)"));
        QVERIFY(problemsOf("{\"name\": \n")
                    .startsWith("my-cell.json: line 2, column 1: not "
                                "valid JSON"));
    }

    void headlessCellRunsExitAsDocumented() {
        QTemporaryDir dir;
        // A built-in cell runs, and runs as its scene does: the same report but for timing.
        const test::HeadlessRun cell =
            test::runHeadless({"--cell", "paper-tracking", "--duration", "3"});
        QCOMPARE(cell.exitCode, 0);
        const test::HeadlessRun scene =
            test::runHeadless({"--scenario", "paper-tracking", "--duration", "3"});
        QCOMPARE(scene.exitCode, 0);
        QJsonObject a = cell.report, b = scene.report;
        a.remove("perception_ms");
        b.remove("perception_ms");
        QVERIFY(a.contains("error"));
        QCOMPARE(a, b);

        // A cell file from disk, relative paths resolved against its folder.
        QDir(dir.path()).mkpath("gains");
        QFile::copy(VGR_GAINS_DIR "/paper.json", dir.filePath("gains/mine.json"));
        const std::string file = dir.filePath("paper.json").toStdString();
        writeFile(file, cellWith(R"("gains": "gains/mine.json")"));
        QCOMPARE(
            test::runHeadless({"--cell", QString::fromStdString(file), "--duration", "1"}).exitCode,
            0);

        // Bad input: exit 2, nothing runs, the message names file, path and problem.
        const std::string bad = dir.filePath("bad.json").toStdString();
        writeFile(bad, cellWith(R"("limits": {"maxLinearSpeed": -5})"));
        const test::HeadlessRun refused =
            test::runHeadless({"--cell", QString::fromStdString(bad)});
        QCOMPARE(refused.exitCode, 2);
        QVERIFY2(refused.stderrText.contains(QString::fromStdString(
                     bad + ": limits.maxLinearSpeed: out of range: -5 must be > 0")),
                 qPrintable(refused.stderrText));
        QVERIFY(refused.report.isEmpty());
        const test::HeadlessRun missing = test::runHeadless({"--cell", dir.filePath("none.json")});
        QCOMPARE(missing.exitCode, 2);
        QVERIFY(missing.stderrText.contains("cannot open cell file"));
        QCOMPARE(
            test::runHeadless({"--cell", "paper-tracking", "--scenario", "contour-car"}).exitCode,
            2);
        // A recording cannot move a robot: a playback cell runs --mode watch only.
        QDir(dir.path()).mkpath("recording");
        const std::string playback = dir.filePath("playback.json").toStdString();
        writeFile(playback, R"({"name": "p", "camera": {"uri": "playback:recording"}})");
        const test::HeadlessRun tracked =
            test::runHeadless({"--cell", QString::fromStdString(playback), "--mode", "track"});
        QCOMPARE(tracked.exitCode, 2);
        QVERIFY2(tracked.stderrText.contains(": camera.uri: a recording cannot move a robot"),
                 qPrintable(tracked.stderrText));
    }

    void savedCellReadsBackEqual() {
        QTemporaryDir dir;
        auto original = loadCell("contour-car");
        QVERIFY(original.ok());
        CellFile cell = original.value();
        // Everything a cell can hold, set away from the defaults.
        cell.description = "round trip";
        cell.gains = loadGainProfile("paper").value();
        cell.gains->axes[2].kp = 1.2345678901234567;
        cell.gainsProfile.clear();
        PerceptionConfig perception;
        perception.bandHalfWidthMm = 22.5;
        perception.orientation = OrientationMethod::PaperWindows;
        perception.partialView.enabled = false;
        cell.perception = perception;
        cell.mountInline = PoseInFlange{{10.0, -20.5, 130.0}, {0.5, -1.25, 90.0}};
        SafetyLimits watchdog;
        watchdog.observationHoldAgeS = 0.12;
        cell.watchdog = watchdog;
        cell.robotLatencyS = 0.025;

        const std::string path = dir.filePath("saved.json").toStdString();
        const Status saved = saveCellFile(cell, path);
        QVERIFY2(saved.ok(), saved.message().c_str());
        const auto back = loadCellFile(path);
        QVERIFY2(back.ok(), back.error().c_str());
        QCOMPARE(QString::fromStdString(cellFileToJson(back.value())),
                 QString::fromStdString(cellFileToJson(cell)));
        QCOMPARE(back->gains->axes[2].kp, 1.2345678901234567);
        QCOMPARE(back->perception->bandHalfWidthMm, 22.5);
        QCOMPARE(back->perception->orientation, OrientationMethod::PaperWindows);
        QVERIFY(!back->perception->partialView.enabled);
        QCOMPARE(back->watchdog->observationHoldAgeS, 0.12);
        QVERIFY(back->cameraInTool()->isApprox(cell.mountInline->pose(), 1e-15));

        // An EGM robot with its settings, a tool and a mount.
        CellFile egm = original.value();
        egm.robotUri = "egm:127.0.0.1:6511";
        egm.egm = egm::egmSettingsFromAddress("127.0.0.1:6511").value();
        egm.egm->linkTimeoutS = 0.08;
        egm.egm->bindHost = "127.0.0.1";
        egm.mountInline = PoseInFlange{{0.0, 0.0, 100.0}, {0.0, 0.0, 0.0}};
        egm.toolName = "tGripper";
        egm.tool = PoseInFlange{{0.0, 0.0, 40.0}, {0.0, 0.0, 0.0}};
        QVERIFY(saveCellFile(egm, path).ok());
        const auto egmBack = loadCellFile(path);
        QVERIFY2(egmBack.ok(), egmBack.error().c_str());
        QCOMPARE(QString::fromStdString(cellFileToJson(egmBack.value())),
                 QString::fromStdString(cellFileToJson(egm)));
        QCOMPARE(egmBack->egm->linkTimeoutS, 0.08);
        // The loops command the camera through tool^-1 * mount: 60 mm beyond the TCP.
        QVERIFY(egmBack->cameraInTool()->translation().isApprox(Eigen::Vector3d(0, 0, 60)));
    }

    void failedSaveLeavesTheOldFileIntact() {
        QTemporaryDir dir;
        const auto cell = loadCell("paper-tracking");
        QVERIFY(cell.ok());
        CellFile changed = cell.value();
        changed.gains = loadGainProfile("paper").value();

        // A file-size limit below the new file's size stands in for a full disk (and stops root
        // too, whom a read-only folder does not): the save fails and the old file stays.
        const std::string savedPath = dir.filePath("cell.json").toStdString();
        QVERIFY(saveCellFile(cell.value(), savedPath).ok());
        const std::string before = readAll(savedPath);
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit saved{};
        getrlimit(RLIMIT_FSIZE, &saved);
        rlimit limit = saved;
        limit.rlim_cur = before.size() / 2;
        QVERIFY(setrlimit(RLIMIT_FSIZE, &limit) == 0);
        const Status failed = saveCellFile(changed, savedPath);
        setrlimit(RLIMIT_FSIZE, &saved);
        QVERIFY(!failed.ok());
        QVERIFY2(failed.message().find("cannot save the cell file") != std::string::npos,
                 failed.message().c_str());
        QCOMPARE(readAll(savedPath), before);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 1);
    }

    void saveIntoReadOnlyFolderFailsAndKeepsTheOldFile() {
        if (geteuid() == 0) QSKIP("root writes into read-only folders; see the long-name case");
        QTemporaryDir dir;
        const auto cell = loadCell("paper-tracking");
        const std::string path = dir.filePath("cell.json").toStdString();
        QVERIFY(saveCellFile(cell.value(), path).ok());
        const std::string before = readAll(path);
        QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner);
        CellFile changed = cell.value();
        changed.gains = loadGainProfile("paper").value();
        const Status failed = saveCellFile(changed, path);
        QFile::setPermissions(
            dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        QVERIFY(!failed.ok());
        QCOMPARE(readAll(path), before);
    }
};

QTEST_GUILESS_MAIN(TestAppCellFile)
#include "test_app_cell_file.moc"
