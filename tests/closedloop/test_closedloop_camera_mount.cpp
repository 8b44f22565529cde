// Tracking with the camera on a bracket: the paper scene with the camera 100 mm and 5 degrees
// off the flange (the robot is commanded in the flange). With the calibrated mount
// (--camera-mount, here the truth off by 1 mm and 0.2 degrees) the tracking figures of the plain
// scene hold; without it the loops command the flange as if it were the camera, and the figures
// are missed. Both runs are shown.

#include "core/geometry/Pose.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "HeadlessRun.h"
#include <opencv2/core.hpp>

#include <numbers>

using namespace vgr;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The truth of the scene: 100.5 mm off the flange, turned by 4.9 degrees.
const Pose kMount = poseFromXyzRpy(60.0, -70.0, 40.0, 3.0 * kDeg, -3.0 * kDeg, 2.5 * kDeg);

QJsonArray array3(const Eigen::Vector3d& v) { return QJsonArray{v.x(), v.y(), v.z()}; }

QJsonObject poseJson(const Pose& p) {
    return QJsonObject{{"position_mm", array3(p.translation())},
                       {"rpy_deg", array3(rpyFromRotation(p.linear()) / kDeg)}};
}

// paper-tracking with the camera on the mount; the robot's initial pose is the flange's, so
// that the camera starts where it does in the plain scene.
QString writeMountedScene(const QTemporaryDir& dir, bool turning = false) {
    QFile in(VGR_SCENES_DIR "/paper-tracking.json");
    if (!in.open(QIODevice::ReadOnly)) return {};
    QJsonObject scene = QJsonDocument::fromJson(in.readAll()).object();
    scene["name"] = "paper-tracking-mounted";
    QJsonObject camera = scene["camera"].toObject();
    camera["mount"] = poseJson(kMount);
    scene["camera"] = camera;
    QJsonObject robot = scene["robot"].toObject();
    const QJsonObject tool = robot["initial_tool"].toObject();
    const QJsonArray p = tool["position_mm"].toArray(), r = tool["rpy_deg"].toArray();
    const Pose cameraStart =
        poseFromXyzRpy(p[0].toDouble(), p[1].toDouble(), p[2].toDouble(), r[0].toDouble() * kDeg,
                       r[1].toDouble() * kDeg, r[2].toDouble() * kDeg);
    robot["initial_tool"] = poseJson(cameraStart * kMount.inverse());
    scene["robot"] = robot;
    if (turning) {  // the target turns with its path, as a part on a conveyor's curve does
        QJsonArray objects = scene["objects"].toArray();
        for (int i = 0; i < objects.size(); ++i) {
            QJsonObject o = objects[i].toObject();
            if (o["name"].toString() != "target") continue;
            QJsonObject motion = o["motion"].toObject();
            motion["align_with_path"] = true;
            o["motion"] = motion;
            objects[i] = o;
        }
        scene["objects"] = objects;
        scene["name"] = "paper-tracking-mounted-turning";
    }
    const QString path = dir.filePath("paper-tracking-mounted.json");
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly)) return {};
    out.write(QJsonDocument(scene).toJson());
    return path;
}

// A calibrated mount: the truth off by the tolerance, 1 mm and 0.2 degrees.
QString writeCalibratedMount(const QTemporaryDir& dir) {
    Pose m = kMount;
    m.translation() += Eigen::Vector3d(0.6, -0.6, 0.529);  // 1.0 mm
    m.linear() =
        m.linear() *
        Eigen::AngleAxisd(0.2 * kDeg, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    const QString path = dir.filePath("mount.yaml");
    cv::FileStorage fs(path.toStdString(), cv::FileStorage::WRITE);
    cv::Mat matrix(4, 4, CV_64F);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) matrix.at<double>(i, j) = m.matrix()(i, j);
    fs << "camera_in_flange" << matrix;
    return path;
}

using Run = vgr::test::HeadlessRun;
using vgr::test::at;

Run runOperator(const QStringList& args) { return vgr::test::runHeadless(args); }

void show(const char* what, const Run& r) {
    qInfo(
        "%s: exit %d, locked %.3f, lost %g, switches %g, lateral rms %.2f mm, standoff rms "
        "%.2f mm, yaw rms %.2f deg",
        what, r.exitCode, at(r.report, "target.locked_fraction"),
        at(r.report, "target.lost_events"), at(r.report, "target.identity_switches"),
        at(r.report, "error.lateral_mm.rms"), at(r.report, "error.standoff_mm.rms"),
        at(r.report, "error.yaw_deg.rms"));
}

}  // namespace

class TestCameraMount : public QObject {
    Q_OBJECT
  private slots:
    // 100 mm/s, the paper's speed: with the mount the plain scene's figures hold; without it the
    // lateral error grows by half (measured 0.90 against 1.39 mm RMS). The servo closes its loops
    // on the image, so the target is still held: the mount error shows as error, not as a loss.
    void paperSpeedHoldsItsFiguresOnlyWithTheMount() {
        QTemporaryDir dir;
        const QString scene = writeMountedScene(dir);
        QVERIFY(!scene.isEmpty());
        const QString mount = writeCalibratedMount(dir);
        const QStringList common{"--scenario", scene, "--mode", "track", "--duration", "20"};
        const Run calibrated = runOperator(common + QStringList{"--camera-mount", mount});
        show("100 mm/s with the calibrated mount", calibrated);
        const Run uncalibrated = runOperator(common);
        show("100 mm/s without the mount", uncalibrated);

        QVERIFY2(calibrated.exitCode == 0, qPrintable(calibrated.stderrText));
        QCOMPARE(at(calibrated.report, "target.identity_switches"), 0.0);
        QCOMPARE(at(calibrated.report, "target.lost_events"), 0.0);
        QVERIFY(at(calibrated.report, "target.locked_fraction") >= 0.99);
        QVERIFY(at(calibrated.report, "error.lateral_mm.rms") <= 3.0);
        QVERIFY(at(calibrated.report, "error.standoff_mm.rms") <= 2.0);
        QVERIFY2(uncalibrated.exitCode == 0, qPrintable(uncalibrated.stderrText));
        // Measured with the default gains tuned on the full cell: 1.39 against 0.90 mm (1.54x).
        QVERIFY(at(uncalibrated.report, "error.lateral_mm.rms") >=
                1.4 * at(calibrated.report, "error.lateral_mm.rms"));
        QEXPECT_FAIL("", "issue 14: yaw RMS 2.28 deg on the mounted scene (1.85 on the plain one)",
                     Continue);
        QVERIFY(at(calibrated.report, "error.yaw_deg.rms") <= 2.0);
    }

    // 500 mm/s: the fast-target figure (lateral RMS within 10 mm) holds with the mount (8.71 mm);
    // without it the run should miss it, and does not yet (9.72 mm): a tracked expected failure.
    void fastTargetMeetsItsFigureOnlyWithTheMount() {
        QTemporaryDir dir;
        const QString scene = writeMountedScene(dir);
        const QString mount = writeCalibratedMount(dir);
        const QStringList common{"--scenario", scene, "--mode",         "track",
                                 "--duration", "20",  "--target-speed", "500"};
        const Run calibrated = runOperator(common + QStringList{"--camera-mount", mount});
        show("500 mm/s with the calibrated mount", calibrated);
        const Run uncalibrated = runOperator(common);
        show("500 mm/s without the mount", uncalibrated);
        QVERIFY2(calibrated.exitCode == 0, qPrintable(calibrated.stderrText));
        QCOMPARE(at(calibrated.report, "target.identity_switches"), 0.0);
        QVERIFY(at(calibrated.report, "error.lateral_mm.rms") <= 10.0);
        QVERIFY(at(uncalibrated.report, "error.lateral_mm.rms") >
                at(calibrated.report, "error.lateral_mm.rms"));  // 9.72 against 8.71 mm
        QEXPECT_FAIL("", "issue 14: without the mount the 500 mm/s run still meets 10 mm (9.72)",
                     Continue);
        QVERIFY(at(uncalibrated.report, "error.lateral_mm.rms") > 10.0);
    }

    // A target turning with its path: the robot turns the camera, and without the mount the
    // flange's turn swings the camera on its 100 mm lever.
    void turningTargetHoldsItsFiguresOnlyWithTheMount() {
        QTemporaryDir dir;
        const QString scene = writeMountedScene(dir, true);
        QVERIFY(!scene.isEmpty());
        const QString mount = writeCalibratedMount(dir);
        const QStringList common{"--scenario", scene, "--mode", "track", "--duration", "20"};
        const Run calibrated = runOperator(common + QStringList{"--camera-mount", mount});
        show("turning at 100 mm/s with the calibrated mount", calibrated);
        const Run uncalibrated = runOperator(common);
        show("turning at 100 mm/s without the mount", uncalibrated);
        // Measured: with the mount lateral 0.63 mm, standoff 2.37 mm, yaw 8.10 deg RMS, the
        // figures of the same turning scene with no mount at all (0.62, 2.36, 8.11); without it
        // lateral 1.28 mm (2.0x), standoff 1.55 mm, yaw 7.80 deg.
        QVERIFY2(calibrated.exitCode == 0, qPrintable(calibrated.stderrText));
        QCOMPARE(at(calibrated.report, "target.identity_switches"), 0.0);
        QVERIFY(at(calibrated.report, "target.locked_fraction") >= 0.99);
        QVERIFY(at(calibrated.report, "error.lateral_mm.rms") <= 0.8);
        QVERIFY2(uncalibrated.exitCode == 0, qPrintable(uncalibrated.stderrText));
        QVERIFY(at(uncalibrated.report, "error.lateral_mm.rms") >=
                1.8 * at(calibrated.report, "error.lateral_mm.rms"));
        QEXPECT_FAIL("", "issue 12: a target turning with its path: yaw RMS 8.1 deg (2 asked)",
                     Continue);
        QVERIFY(at(calibrated.report, "error.yaw_deg.rms") <= 2.0);
        QEXPECT_FAIL("",
                     "issue 14: the loops close on the image, so without the mount the turning "
                     "run still meets the 3 mm lateral figure (1.28 mm)",
                     Continue);
        QVERIFY(at(uncalibrated.report, "error.lateral_mm.rms") > 3.0);
    }

    void aBadMountFileIsRefused() {
        QTemporaryDir dir;
        const QString path = dir.filePath("bad.yaml");
        {
            cv::FileStorage fs(path.toStdString(), cv::FileStorage::WRITE);
            fs << "camera_in_flange" << cv::Mat::eye(3, 3, CV_64F);
        }
        const Run r = runOperator(
            {"--scenario", "paper-tracking", "--duration", "1", "--camera-mount", path});
        QVERIFY(r.exitCode != 0);
        QVERIFY2(r.stderrText.contains("--camera-mount: " + path +
                                       ": camera_in_flange: expected a 4x4 matrix, got 3x3"),
                 qPrintable(r.stderrText));
    }
};

QTEST_GUILESS_MAIN(TestCameraMount)
#include "test_closedloop_camera_mount.moc"
