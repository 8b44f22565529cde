// The whole calibration procedure in lockstep on the simulated cell, against the scene's truth:
// a chessboard on the table, a camera 100 mm and 5 degrees off the flange, lens distortion in
// both images and a right camera turned and shifted a little. The robot visits the hand-eye
// pose plan through the safety limiter; at each pose the board is detected in both images; the
// stereo pair is calibrated from these views, then the mount from the flange poses and the
// board poses (solvePnP with the calibrated left camera).

#include "core/calibration/CalibrationMove.h"
#include "core/calibration/HandEyeCalibrationFile.h"
#include "core/calibration/HandEyeCalibrator.h"
#include "core/calibration/HandEyePoseGenerator.h"
#include "core/calibration/StereoCalibrator.h"
#include "core/control/SafetyLimiter.h"
#include "drivers/CameraMountedRobot.h"
#include "drivers/sim/SimCell.h"

#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <cstdio>
#include <numbers>

using namespace vgr;
using namespace vgr::calib;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kStandoffMm = 550.0;
constexpr double kBaselineMm = 90.0;

const Pose kMount = poseFromXyzRpy(60.0, -70.0, 40.0, 3.0 * kDeg, -3.0 * kDeg, 2.5 * kDeg);

// The left camera looks straight down at a point half a baseline to the side of the board's
// centre, so that the board is seen whole by both cameras.
Pose startCamera() {
    return poseFromXyzRpy(600.0 - 0.5 * kBaselineMm, 0.0, 3.0 + kStandoffMm, std::numbers::pi, 0.0,
                          0.0);
}
Pose startFlange() { return startCamera() * kMount.inverse(); }

std::string sceneJson() {
    const Pose f = startFlange();
    const Eigen::Vector3d rpy = rpyFromRotation(f.linear()) / kDeg;
    char text[2048];
    std::snprintf(text, sizeof text, R"({
      "name": "calibration-board",
      "table": {"height_mm": 0, "size_mm": [1600, 1200], "center_mm": [600, 0]},
      "camera": {
        "focal_px": 650, "baseline_mm": %.1f, "fps": 5, "render_right": true,
        "mount": {"position_mm": [60, -70, 40], "rpy_deg": [3, -3, 2.5]},
        "distortion_left": [-0.12, 0.05, 0.0005, -0.0003, 0.0],
        "distortion_right": [-0.10, 0.04, -0.0004, 0.0002, 0.0],
        "right_offset": {"position_mm": [0.4, -0.8, 0.6], "rpy_deg": [0.3, -0.4, 0.2]}
      },
      "objects": [{"name": "board", "shape": "plate", "surface": "chessboard",
                   "board": {"inner_corners": [9, 6], "square_mm": 30},
                   "size_mm": [330, 240, 3], "position_mm": [600, 0], "yaw_deg": 0}],
      "defaults": {"track_target": "board"},
      "robot": {"initial_tool": {"position_mm": [%.6f, %.6f, %.6f],
                                 "rpy_deg": [%.9f, %.9f, %.9f]}}
    })",
                  kBaselineMm, f.translation().x(), f.translation().y(), f.translation().z(),
                  rpy[0], rpy[1], rpy[2]);
    return text;
}

}  // namespace

class SimCellCalibrationTest : public QObject {
    Q_OBJECT

  private slots:
    void wholeProcedureMatchesTheTruth() {
        auto scene = sim::parseScene(sceneJson(), "calibration-board");
        QVERIFY2(scene.ok(), scene.error().c_str());
        sim::SimCell cell(scene.value(), 1);
        auto robot = cell.robot();
        auto camera = cell.camera();
        QVERIFY(robot->connect().ok());
        QVERIFY(robot->setEnabled(true).ok());

        HandEyePoseSettings settings;
        // The pivot from the mount as drawn (here the truth rounded to 10 mm and 1 degree would
        // do as well: it only keeps the board in view).
        settings.pivotInFlange = kMount * Eigen::Vector3d(0.5 * kBaselineMm, 0.0, kStandoffMm);
        settings.moveSpeedMmS = 150.0;
        settings.moveAngularSpeedDegS = 20.0;
        SafetyLimits limits;
        auto plan = planHandEyePoses(startFlange(), settings, limits);
        QVERIFY2(plan.ok(), plan.error().c_str());
        QCOMPARE(plan->acceptedCount(), 16);

        CalibrationBoard board;
        board.cols = 9;
        board.rows = 6;
        board.squareMm = 30.0;
        const BoardDetector detector(board);
        SafetyLimiter limiter(limits);
        HandEyeSequence sequence(plan.value(), startFlange(), 0.4);
        const double dt = 0.01;
        double now = 0.0;
        cell.advanceTo(now);
        sequence.start(now, robot->state(), limiter);
        std::vector<StereoSample> stereo;
        std::vector<Pose> flangePoses;
        double waitingSince = -1.0;
        while (sequence.phase() != HandEyeSequence::Phase::Done && now < 300.0) {
            now += dt;
            const auto frames = cell.advanceTo(now);
            if (sequence.phase() == HandEyeSequence::Phase::ReadyForSample) {
                // The camera captures only while the robot stands still at a pose.
                if (waitingSince < 0.0) {
                    waitingSince = now;
                    QVERIFY(camera->start().ok());
                }
                for (const auto& f : frames) {
                    if (f->timestampS < waitingSince) continue;
                    StereoSample s;
                    s.name = "pose " + std::to_string(sequence.poseIndex() + 1);
                    s.leftSize = f->left.size();
                    s.rightSize = f->right.size();
                    s.left = detector.detect(f->left);
                    s.right = detector.detect(f->right);
                    stereo.push_back(s);
                    flangePoses.push_back(robot->state().toolInBase);
                    camera->stop();
                    waitingSince = -1.0;
                    sequence.sampleTaken(now);
                    break;
                }
            }
            const RobotCommand command = sequence.tick(now, robot->state(), limiter);
            QVERIFY(robot->send(command).ok());
        }
        std::printf("lockstep: %zu samples in %.1f simulated s, %llu commands limited\n",
                    stereo.size(), now, static_cast<unsigned long long>(limiter.clampedCommands()));
        QCOMPARE(sequence.phase(), HandEyeSequence::Phase::Done);
        QCOMPARE(stereo.size(), std::size_t(16));

        auto calibration = calibrateStereo(stereo, detector);
        QVERIFY2(calibration.ok(), calibration.error().c_str());
        const StereoCalibration& c = calibration.value();
        for (const auto& r : c.rejected)
            std::printf("  rejected %s: %s\n", r.name.c_str(), r.reason.c_str());

        const auto& cam = scene->camera;
        const double cx = 0.5 * (cam.width - 1), cy = 0.5 * (cam.height - 1);
        const Pose rightInLeft = cam.rightInLeft();
        const Eigen::Matrix3d trueR = rightInLeft.linear().transpose();  // x_r = R x_l + T
        const Eigen::Vector3d trueT = -trueR * rightInLeft.translation();
        Eigen::Matrix3d R;
        Eigen::Vector3d T;
        cv::cv2eigen(c.R, R);
        cv::cv2eigen(c.T, T);
        double focalError = 0.0, principalError = 0.0;
        for (const cv::Mat& K : {c.K1, c.K2}) {
            focalError = std::max({focalError, std::abs(K.at<double>(0, 0) / cam.focalPx - 1.0),
                                   std::abs(K.at<double>(1, 1) / cam.focalPx - 1.0)});
            principalError = std::max({principalError, std::abs(K.at<double>(0, 2) - cx),
                                       std::abs(K.at<double>(1, 2) - cy)});
        }
        const double baselineError = std::abs(T.norm() - trueT.norm());
        const double rotationErrorDeg = angularDistance(R, trueR) / kDeg;
        std::printf(
            "stereo: RMS %.3f px, epipolar %.3f px; focal %.4f %% off, principal point "
            "%.2f px off, baseline %.3f mm (true %.3f, %.3f off), right rotation %.4f deg "
            "off; k1 %.4f (true %.4f)\n",
            c.rms, c.epipolarRmsPx, 100.0 * focalError, principalError, T.norm(), trueT.norm(),
            baselineError, rotationErrorDeg, c.D1.at<double>(0), cam.distortionLeft[0]);
        QVERIFY2(focalError < 0.003, "focal length off by 0.3 % or more");
        QVERIFY2(principalError < 2.0, "principal point off by 2 px or more");
        QVERIFY2(baselineError < 0.3, "baseline off by 0.3 mm or more");
        QVERIFY2(rotationErrorDeg < 0.1, "right camera's rotation off by 0.1 degrees or more");

        std::vector<HandEyeSample> samples;
        for (std::size_t i = 0; i < stereo.size(); ++i) {
            if (!stereo[i].left.found()) continue;
            HandEyeSample s;
            s.flangeInBase = flangePoses[i];
            s.corners = stereo[i].left.corners;
            s.ids = stereo[i].left.ids;
            auto pose = boardPoseFromCorners(board, s.corners, s.ids, c.K1, c.D1);
            QVERIFY2(pose.ok(), pose.error().c_str());
            s.boardInCamera = pose.value();
            samples.push_back(s);
        }
        auto handEye = calibrateHandEye(samples, board, c.K1, c.D1);
        QVERIFY2(handEye.ok(), handEye.error().c_str());
        for (const auto& s : handEye->solutions) {
            if (!s.ok()) {
                std::printf("%-11s failed: %s\n", toString(s.method), s.problem.c_str());
                continue;
            }
            std::printf(
                "%-11s AX-XB %.3f mm %.4f deg, reprojection %.3f px; mount %.3f mm %.4f "
                "deg off\n",
                toString(s.method), s.residualMm, s.residualDeg, *s.reprojectionPx,
                (s.cameraInFlange.translation() - kMount.translation()).norm(),
                angularDistance(s.cameraInFlange.linear(), kMount.linear()) / kDeg);
        }
        const Pose& mount = handEye->chosen().cameraInFlange;
        const double mountMm = (mount.translation() - kMount.translation()).norm();
        const double mountDeg = angularDistance(mount.linear(), kMount.linear()) / kDeg;
        std::printf("chosen %s: mount %.3f mm and %.4f deg off\n",
                    toString(handEye->chosen().method), mountMm, mountDeg);
        QVERIFY2(mountMm < 1.0, "mount off by 1 mm or more");
        QVERIFY2(mountDeg < 0.2, "mount off by 0.2 degrees or more");

        // The mount as the loops load it (--camera-mount).
        QTemporaryDir dir;
        const std::string path = dir.filePath("mount.yaml").toStdString();
        QVERIFY(writeHandEyeCalibration(handEye.value(), samples.size(), path).ok());
        const auto read = readCameraMount(path);
        QVERIFY2(read.ok(), read.error().c_str());
        QVERIFY((read->matrix() - mount.matrix()).cwiseAbs().maxCoeff() < 1e-9);
    }

    // The loops see the camera through the mount: its pose, and its velocity as a point riding on
    // the turning flange; a command for the camera becomes the flange pose that puts it there.
    void mountedRobotConvertsPosesAndVelocities() {
        RobotState flange;
        flange.toolInBase = poseFromXyzRpy(500, 20, 600, 3.0, 0.2, -1.0);
        flange.toolVelocity << 30, -10, 5, 0.2, -0.4, 0.3;
        const RobotState camera = cameraStateFromFlange(flange, kMount);
        QVERIFY((camera.toolInBase.matrix() - (flange.toolInBase * kMount).matrix()).norm() < 1e-9);
        // Finite difference: the flange 1 ms later, the camera on it.
        const double dt = 1e-6;
        Pose later = flange.toolInBase;
        later.translation() += flange.toolVelocity.head<3>() * dt;
        const Eigen::Vector3d w = flange.toolVelocity.tail<3>();
        later.linear() = Eigen::AngleAxisd(w.norm() * dt, w.normalized()) * later.linear();
        const Eigen::Vector3d moved =
            ((later * kMount).translation() - camera.toolInBase.translation()) / dt;
        QVERIFY((moved - camera.toolVelocity.head<3>()).norm() < 1e-3);
        QVERIFY((camera.toolVelocity.tail<3>() - w).norm() < 1e-12);

        RobotCommand c;
        c.targetToolInBase = camera.toolInBase;
        c.velocityFeedForward = camera.toolVelocity;
        const RobotCommand f = flangeCommandFromCamera(c, kMount);
        QVERIFY((f.targetToolInBase.matrix() - flange.toolInBase.matrix()).norm() < 1e-9);
        QVERIFY((f.velocityFeedForward - flange.toolVelocity).norm() < 1e-9);
    }
};

QTEST_GUILESS_MAIN(SimCellCalibrationTest)
#include "test_calibration_sim_cell.moc"
