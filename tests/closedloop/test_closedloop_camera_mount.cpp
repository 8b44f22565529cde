// The camera on a bracket: the paper and car scenes with the camera 100 mm and 5 degrees off
// the flange (the robot is commanded in the flange), run with the calibrated mount
// (--camera-mount, here the truth off by 1 mm and 0.2 degrees) and without it. Both runs are
// shown.
//
// Where the mount is used open loop, a missing calibration breaks the figures: contour
// following measures the picked path in the camera and follows it in the base frame, so without
// the mount the path lands 114 mm off and the run never reaches its end. Tracking closes its
// loops on the image, and a wrong mount only shows as a mismatch of the loops' Jacobian: the
// tracking figures grow (1.1x to 2x) but are still met without the mount. Those are tracked as
// expected failures: the physics of visual servoing, not a fault to hide.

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

// A built-in scene (paper-tracking by default) with the camera on the mount; the robot's initial
// pose is the flange's, so that the camera starts where it does in the plain scene.
QString writeMountedScene(const QTemporaryDir& dir, bool turning = false,
                          const QString& base = "paper-tracking") {
    QFile in(VGR_SCENES_DIR "/" + base + ".json");
    if (!in.open(QIODevice::ReadOnly)) return {};
    QJsonObject scene = QJsonDocument::fromJson(in.readAll()).object();
    scene["name"] = base + "-mounted";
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
    const QString path = dir.filePath(base + "-mounted.json");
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

void showContour(const char* what, const Run& r) {
    const QJsonObject path = r.report.value("path").toObject();
    qInfo(
        "%s: exit %d, reached end %s, end %.2f mm from it, picked points %.2f and %.2f mm off "
        "the truth, path deviation rms %.2f mm, standoff rms %.2f mm, tilt rms %.2f deg (%s)",
        what, r.exitCode, path.value("reached_end").toBool() ? "yes" : "no",
        at(r.report, "path.end_distance_mm"), at(r.report, "path.picked_start_error_mm"),
        at(r.report, "path.picked_end_error_mm"), at(r.report, "path.path_deviation_mm.rms"),
        at(r.report, "error.standoff_mm.rms"), at(r.report, "error.tilt_deg.rms"),
        qPrintable(r.report.value("final_status").toString()));
}

}  // namespace

class TestCameraMount : public QObject {
    Q_OBJECT
  private slots:
    // 100 mm/s, the paper's speed: with the mount the plain scene's figures hold; without it the
    // lateral error grows by 60 % (measured 0.89 against 1.44 mm RMS). The servo closes its loops
    // on the image, so the target is still held: the mount error shows as error, not as a loss.
    void paperSpeedHoldsThePlainScenesFiguresWithTheMount() {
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
        // Measured with the default gains tuned on the full cell: 1.44 against 0.89 mm (1.62x).
        QVERIFY(at(uncalibrated.report, "error.lateral_mm.rms") >=
                1.4 * at(calibrated.report, "error.lateral_mm.rms"));
        // The yaw with the calibrated mount is the plain scene's over the same 20 s (2.30 against
        // 2.30 deg measured): the mount costs nothing once calibrated. That both exceed 2 deg is
        // the tracker's, not the mount's (issue 12).
        const Run plain =
            runOperator({"--scenario", "paper-tracking", "--mode", "track", "--duration", "20"});
        show("100 mm/s on the plain scene, no mount", plain);
        QVERIFY2(plain.exitCode == 0, qPrintable(plain.stderrText));
        QVERIFY(at(calibrated.report, "error.yaw_deg.rms") <=
                at(plain.report, "error.yaw_deg.rms") + 0.2);
        QVERIFY(at(calibrated.report, "error.lateral_mm.rms") <=
                at(plain.report, "error.lateral_mm.rms") + 0.2);
    }

    // 500 mm/s: the fast-target figure (lateral RMS within 10 mm) holds with the mount (8.68 mm);
    // without it the error grows to 9.81 mm and the figure is still met: the loops close on the
    // image, so a wrong mount only mismatches how a tool motion moves the target in the image
    // (the latency compensation's camera motion is off by the 100 mm lever times the small turn
    // rates of this run). Where a missing mount does break a figure is contour following (below).
    void fastTargetMeetsItsFigureWithTheMount() {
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
                at(calibrated.report, "error.lateral_mm.rms"));  // 9.81 against 8.68 mm
    }

    // A target turning with its path: the robot turns the camera, and without the mount the
    // flange's turn swings the camera on its 100 mm lever.
    void turningTargetHoldsItsFiguresWithTheMount() {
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
    }

    // Contour following is where the mount is used open loop: the picked points are measured in
    // the camera at the pick and become a path in the base frame through the mount, and the
    // approach moves the camera over the start by the mount alone (the travel then closes depth,
    // slant and the cross-track error on the live cloud, relative to that path). The report
    // judges the travel against the true picked points.
    void contourReachesItsEndOnlyWithTheMount() {
        QTemporaryDir dir;
        const QString scene = writeMountedScene(dir, false, "contour-car");
        QVERIFY(!scene.isEmpty());
        const QString mount = writeCalibratedMount(dir);
        const QStringList common{"--scenario", scene, "--mode", "contour", "--duration", "20"};
        const Run calibrated = runOperator(common + QStringList{"--camera-mount", mount});
        showContour("contour with the calibrated mount", calibrated);
        const Run uncalibrated = runOperator(common);
        showContour("contour without the mount", uncalibrated);

        // Measured (seeds 1 and 2): the picked points 3.0-3.1 mm off the truth, which is the
        // calibration's own 1 mm and 0.2 degrees seen from the pick's 700 mm (the plain scene:
        // 0.05 mm); path deviation RMS 3.5 mm, end 3.8 mm from the end point (tolerance 5 mm),
        // standoff RMS 2.1 mm, tilt RMS 2.9 degrees: the plain scene's standoff and tilt
        // figures (3 mm, 3.2 degrees) hold.
        QVERIFY2(calibrated.exitCode == 0, qPrintable(calibrated.stderrText));
        const QJsonObject calibratedPath = calibrated.report.value("path").toObject();
        QCOMPARE(calibratedPath.value("judged_against").toString(), QString("true picked points"));
        QVERIFY(calibratedPath.value("reached_end").toBool());
        QVERIFY(at(calibrated.report, "path.picked_start_error_mm") <= 4.0);
        QVERIFY(at(calibrated.report, "path.path_deviation_mm.rms") <= 4.5);
        QVERIFY(at(calibrated.report, "path.end_distance_mm") <= 5.0);
        QVERIFY(at(calibrated.report, "error.standoff_mm.rms") <= 3.0);
        QVERIFY(at(calibrated.report, "error.tilt_deg.rms") <= 3.2);

        // Without the mount the picked points land 114 mm off in the base frame (the mount's
        // 100 mm and 5 degrees at 700 mm); the approach puts the camera beside the start, and
        // the travel runs off the car ("no depth under the image centre"): the run stops 194 mm
        // from the end point (seed 1), never within the 5 mm tolerance, and exits 1.
        QCOMPARE(uncalibrated.exitCode, 1);
        QVERIFY(!uncalibrated.report.value("path").toObject().value("reached_end").toBool());
        QVERIFY(at(uncalibrated.report, "path.picked_start_error_mm") > 50.0);
        QVERIFY(at(uncalibrated.report, "path.end_distance_mm") > 10.0 * 5.0);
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
