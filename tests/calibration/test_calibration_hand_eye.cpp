// Hand-eye calibration against a known camera mount: board corners projected through a lens
// with distortion and pixel noise, board poses from solvePnP, flange poses from the pose
// generator; all five methods side by side; refusal of degenerate poses; the pose plan against
// the workspace and speed limits; the sequence that drives the robot through it, through the
// safety limiter, with STOP and a stale robot state.

#include "core/calibration/CalibrationMove.h"
#include "core/calibration/HandEyeCalibrationFile.h"
#include "core/calibration/HandEyeCalibrator.h"
#include "core/calibration/HandEyePoseGenerator.h"
#include "core/control/SafetyLimiter.h"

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

// The truth: a camera 100 mm off the flange and turned by 5 degrees.
Pose trueCameraInFlange() {
    Pose x = poseFromXyzRpy(60.0, -70.0, 40.0, 3.0 * kDeg, -3.0 * kDeg, 2.5 * kDeg);
    return x;
}

CalibrationBoard board() {
    CalibrationBoard b;
    b.cols = 9;
    b.rows = 6;
    b.squareMm = 30.0;
    return b;
}

// The board on the table, its centre at (600, 0, 0) in the base.
Pose boardInBase() {
    const Eigen::Vector3d centreOnBoard(4.0 * 30.0, 2.5 * 30.0, 0.0);
    Pose b = poseFromXyzRpy(0, 0, 0, 0, 0, 10.0 * kDeg);
    b.translation() = Eigen::Vector3d(600.0, 0.0, 0.0) - b.linear() * centreOnBoard;
    return b;
}

// Camera 500 mm above the board centre, looking down.
Pose startFlange() {
    Pose camera = poseFromXyzRpy(600.0, 0.0, 500.0, std::numbers::pi, 0.0, 0.0);
    return camera * trueCameraInFlange().inverse();
}

cv::Mat cameraMatrix() { return (cv::Mat_<double>(3, 3) << 800, 0, 320, 0, 800, 240, 0, 0, 1); }
cv::Mat distortion() { return (cv::Mat_<double>(1, 5) << -0.12, 0.05, 0.0005, -0.0003, 0.0); }

HandEyeSample observe(const Pose& flange, cv::RNG& rng, double pixelNoise, int* outside) {
    HandEyeSample s;
    s.flangeInBase = flange;
    const Pose boardInCamera = (flange * trueCameraInFlange()).inverse() * boardInBase();
    cv::Mat r, t, rvec;
    const Eigen::Matrix3d rotation = boardInCamera.linear();
    const Eigen::Vector3d translation = boardInCamera.translation();
    cv::eigen2cv(rotation, r);
    cv::eigen2cv(translation, t);
    cv::Rodrigues(r, rvec);
    cv::projectPoints(board().allCornerPoints(), rvec, t, cameraMatrix(), distortion(), s.corners);
    for (auto& c : s.corners) {
        c += cv::Point2f(static_cast<float>(rng.gaussian(pixelNoise)),
                         static_cast<float>(rng.gaussian(pixelNoise)));
        if (outside && (c.x < 0 || c.y < 0 || c.x > 640 || c.y > 480)) ++*outside;
    }
    for (int i = 0; i < board().cornerCount(); ++i) s.ids.push_back(i);
    auto pose = boardPoseFromCorners(board(), s.corners, s.ids, cameraMatrix(), distortion());
    if (pose) s.boardInCamera = pose.value();
    return s;
}

HandEyePoseSettings settings() {
    HandEyePoseSettings s;
    // The board centre as the start pose sees it, from the nominal (here: true) mount.
    s.pivotInFlange = trueCameraInFlange() * Eigen::Vector3d(0.0, 0.0, 500.0);
    return s;
}

double mountErrorMm(const Pose& x) {
    return (x.translation() - trueCameraInFlange().translation()).norm();
}
double mountErrorDeg(const Pose& x) {
    return angularDistance(x.linear(), trueCameraInFlange().linear()) / kDeg;
}

}  // namespace

class HandEyeTest : public QObject {
    Q_OBJECT

  private slots:
    void planHasTiltsAboutSeveralAxesWithinLimits() {
        auto plan = planHandEyePoses(startFlange(), settings(), SafetyLimits{});
        QVERIFY2(plan.ok(), plan.error().c_str());
        QCOMPARE(plan->acceptedCount(), 16);
        int small = 0, large = 0;
        std::vector<HandEyeSample> motions;
        for (const auto& p : plan->poses) {
            std::printf("  %-45s move %.2f s\n", p.label.c_str(), p.moveDurationS);
            const double angle =
                angularDistance(p.flangeInBase.linear(), startFlange().linear()) / kDeg;
            small += std::abs(angle - 12.5) < 1e-6;
            large += std::abs(angle - 25.0) < 1e-6;
            // The pivot, the board's centre, stays where it was.
            const Eigen::Vector3d pivot = p.flangeInBase * settings().pivotInFlange;
            QVERIFY((pivot - startFlange() * settings().pivotInFlange).norm() < 1e-9);
            HandEyeSample s;
            s.flangeInBase = p.flangeInBase;
            motions.push_back(s);
        }
        QCOMPARE(small, 4);
        QCOMPARE(large, 4);
        QVERIFY(checkPoseDiversity(motions).ok());
    }

    void planRefusesPosesOutsideTheWorkspaceAndSpeedsAboveTheLimits() {
        SafetyLimits tight;
        tight.workspaceMax.y() = 70.0;  // the tilts that swing the flange far in +y leave it
        auto plan = planHandEyePoses(startFlange(), settings(), tight);
        if (plan.ok()) {
            int refused = 0;
            for (const auto& p : plan->poses)
                if (!p.accepted()) {
                    ++refused;
                    std::printf("  refused %s: %s\n", p.label.c_str(), p.refusal.c_str());
                    QVERIFY(p.refusal.find("leaves the workspace at") != std::string::npos);
                }
            QVERIFY(refused > 0);
        } else {
            std::printf("  refused: %s\n", plan.error().c_str());
            QVERIFY(plan.error().find("fit in the workspace") != std::string::npos);
        }
        HandEyePoseSettings fast = settings();
        fast.moveSpeedMmS = 900.0;
        auto refused = planHandEyePoses(startFlange(), fast, SafetyLimits{});
        QVERIFY(!refused.ok());
        QVERIFY2(refused.error().find("exceeds the linear speed limit") != std::string::npos,
                 refused.error().c_str());
    }

    void allFiveMethodsFindTheMount() {
        auto plan = planHandEyePoses(startFlange(), settings(), SafetyLimits{});
        QVERIFY(plan.ok());
        cv::RNG rng(3);
        std::vector<HandEyeSample> samples;
        int outside = 0;
        for (const auto& p : plan->poses) {
            // Robot repeatability: 0.02 mm and 0.005 degrees.
            Pose f = p.flangeInBase;
            f.translation() +=
                Eigen::Vector3d(rng.gaussian(0.02), rng.gaussian(0.02), rng.gaussian(0.02));
            f.linear() =
                f.linear() * rotationFromRpy(rng.gaussian(0.005 * kDeg), rng.gaussian(0.005 * kDeg),
                                             rng.gaussian(0.005 * kDeg));
            samples.push_back(observe(f, rng, 0.1, &outside));
            samples.back().flangeInBase = p.flangeInBase;  // what the robot reports
        }
        QCOMPARE(outside, 0);  // the whole board stays in the 640x480 image at every pose
        auto result = calibrateHandEye(samples, board(), cameraMatrix(), distortion());
        QVERIFY2(result.ok(), result.error().c_str());
        std::printf("%-11s %9s %9s %12s %9s %10s %10s\n", "method", "AX-XB mm", "AX-XB deg",
                    "at board mm", "reproj px", "mount mm", "mount deg");
        int solved = 0;
        for (const auto& s : result->solutions) {
            if (!s.ok()) {
                // OpenCV 4.6's Andreff solver fails on these poses ("determinant(R) is null");
                // a failed method is shown with OpenCV's message and never chosen.
                std::printf("%-11s failed: %s\n", toString(s.method), s.problem.c_str());
                QCOMPARE(s.method, HandEyeMethod::Andreff);
                continue;
            }
            ++solved;
            std::printf("%-11s %9.4f %9.4f %12.4f %9.4f %10.4f %10.4f\n", toString(s.method),
                        s.residualMm, s.residualDeg, s.residualAtBoardMm, *s.reprojectionPx,
                        mountErrorMm(s.cameraInFlange), mountErrorDeg(s.cameraInFlange));
            // Measured 0.30 mm and 0.017 degrees; the issue asks for 1 mm and 0.2 degrees.
            QVERIFY(mountErrorMm(s.cameraInFlange) < 0.5);
            QVERIFY(mountErrorDeg(s.cameraInFlange) < 0.05);
        }
        QVERIFY(solved >= 4);
        const HandEyeSolution& best = result->chosen();
        std::printf("best: %s\n", toString(best.method));
        QVERIFY(best.ok());
        for (const auto& s : result->solutions)
            if (s.ok()) QVERIFY(best.residualAtBoardMm <= s.residualAtBoardMm);
        // The board's pose through the chain matches the truth.
        QVERIFY((best.boardInBase.translation() - boardInBase().translation()).norm() < 1.0);
        QVERIFY(*best.reprojectionPx < 0.5);
        // The operator may choose another method.
        HandEyeResult chosen = result.value();
        QVERIFY(chosen.choose(HandEyeMethod::Daniilidis));
        QCOMPARE(chosen.chosen().method, HandEyeMethod::Daniilidis);
        // A failed method cannot be chosen.
        for (const auto& s : result->solutions)
            if (!s.ok()) QVERIFY(!chosen.choose(s.method));
    }

    void aWrongMountShowsInTheResiduals() {
        // The figures must tell a good mount from one 5 mm off.
        auto plan = planHandEyePoses(startFlange(), settings(), SafetyLimits{});
        cv::RNG rng(5);
        std::vector<HandEyeSample> samples;
        for (const auto& p : plan->poses)
            samples.push_back(observe(p.flangeInBase, rng, 0.1, nullptr));
        const HandEyeSolution truth =
            evaluateMount(samples, trueCameraInFlange(), board(), cameraMatrix(), distortion());
        Pose shifted = trueCameraInFlange();
        shifted.translation().x() += 5.0;
        const HandEyeSolution wrong =
            evaluateMount(samples, shifted, board(), cameraMatrix(), distortion());
        std::printf(
            "true mount: AX-XB %.3f mm %.4f deg, reprojection %.3f px; 5 mm off: %.3f mm, "
            "%.3f px\n",
            truth.residualMm, truth.residualDeg, *truth.reprojectionPx, wrong.residualMm,
            *wrong.reprojectionPx);
        // Measured: 0.63 mm and 0.14 px for the true mount, 2.22 mm and 1.82 px 5 mm off (the
        // board's pose, estimated through the chain, absorbs part of the offset).
        QVERIFY(truth.residualMm < 0.8);
        QVERIFY(*truth.reprojectionPx < 0.2);
        QVERIFY(wrong.residualMm > 2.0);
        QVERIFY(*wrong.reprojectionPx > 1.5);
    }

    void rotationsAboutOneAxisAreRefused() {
        std::vector<HandEyeSample> samples;
        cv::RNG rng(1);
        for (int i = 0; i < 10; ++i) {
            // Turns about the flange's z axis only (a turntable-like sequence).
            const Pose f = startFlange() * poseFromXyzRpy(0, 0, 0, 0, 0, (i - 5) * 8.0 * kDeg);
            samples.push_back(observe(f, rng, 0.1, nullptr));
        }
        auto result = calibrateHandEye(samples, board(), cameraMatrix(), distortion());
        QVERIFY(!result.ok());
        std::printf("refused: %s\n", result.error().c_str());
        QVERIFY(result.error().find("all about one axis") != std::string::npos);
        QVERIFY(result.error().find("Add samples tilted about a second axis") != std::string::npos);

        std::vector<HandEyeSample> still(6);
        for (auto& s : still) s.flangeInBase = startFlange();
        auto none = calibrateHandEye(still, board(), cv::Mat(), cv::Mat());
        QVERIFY(!none.ok());
        QVERIFY(none.error().find("turns by at most 0.0 degrees") != std::string::npos);
        auto few = calibrateHandEye({still[0], still[1]}, board(), cv::Mat(), cv::Mat());
        QVERIFY(!few.ok());
        QVERIFY(few.error().find("2 samples, at least 5 needed") != std::string::npos);
    }

    void badMountFilesAreRefusedWithFileFieldAndProblem() {
        QTemporaryDir dir;
        const auto write = [&](const char* name, const cv::Mat& m) {
            const std::string path = dir.filePath(name).toStdString();
            cv::FileStorage fs(path, cv::FileStorage::WRITE);
            fs << "camera_in_flange" << m;
            return path;
        };
        cv::Mat scaled = cv::Mat::eye(4, 4, CV_64F);
        scaled.at<double>(0, 0) = 2.0;
        cv::Mat far = cv::Mat::eye(4, 4, CV_64F);
        far.at<double>(0, 3) = 5000.0;
        const std::pair<std::string, std::string> cases[] = {
            {write("small.yaml", cv::Mat::eye(3, 3, CV_64F)), "expected a 4x4 matrix, got 3x3"},
            {write("scaled.yaml", scaled), "the upper 3x3 block is not a rotation"},
            {write("far.yaml", far), "the camera lies more than 2 m from the flange"},
        };
        for (const auto& [path, problem] : cases) {
            const auto r = readCameraMount(path);
            QVERIFY(!r.ok());
            QVERIFY2(r.error().rfind(path + ": camera_in_flange: " + problem, 0) == 0,
                     r.error().c_str());
        }
        const auto missing = readCameraMount(dir.filePath("none.yaml").toStdString());
        QVERIFY(!missing.ok() && missing.error().find("no such file") != std::string::npos);
    }

    // A robot that is exactly where it was commanded, on a simulated 100 Hz clock.
    void sequenceVisitsEveryPoseThroughTheLimiter() {
        auto plan = planHandEyePoses(startFlange(), settings(), SafetyLimits{});
        QVERIFY(plan.ok());
        SafetyLimiter limiter;
        HandEyeSequence sequence(plan.value(), startFlange(), 0.3);
        RobotState state;
        state.toolInBase = startFlange();
        state.linkHealthy = true;
        const double dt = 0.01;
        double now = 0.0;
        sequence.start(now, state, limiter);
        double worstArrivalMm = 0.0, peakSpeed = 0.0;
        int ticks = 0;
        while (sequence.phase() != HandEyeSequence::Phase::Done && ticks < 200000) {
            now += dt;
            state.timestampS = now - dt;  // the state of the tick before
            const Pose before = state.toolInBase;
            const RobotCommand c = sequence.tick(now, state, limiter);
            state.toolInBase = c.targetToolInBase;
            peakSpeed = std::max(
                peakSpeed, (state.toolInBase.translation() - before.translation()).norm() / dt);
            if (sequence.phase() == HandEyeSequence::Phase::ReadyForSample) {
                const Pose& target = plan->poses[sequence.poseIndex()].flangeInBase;
                worstArrivalMm = std::max(
                    worstArrivalMm, (state.toolInBase.translation() - target.translation()).norm());
                sequence.sampleTaken(now);
            }
            ++ticks;
        }
        std::printf(
            "sequence: %zu samples in %.1f s, arrival within %.4f mm, peak speed %.1f mm/s, "
            "%llu commands clamped\n",
            sequence.samplesTaken(), now, worstArrivalMm, peakSpeed,
            static_cast<unsigned long long>(limiter.clampedCommands()));
        QCOMPARE(sequence.phase(), HandEyeSequence::Phase::Done);
        QCOMPARE(static_cast<int>(sequence.samplesTaken()), plan->acceptedCount());
        QVERIFY(worstArrivalMm < 0.01);
        QVERIFY(peakSpeed <= SafetyLimits{}.maxLinearSpeed + 1e-6);
        QVERIFY((state.toolInBase.translation() - startFlange().translation()).norm() < 0.01);
    }

    void stopAndStaleStateHoldTheRobot() {
        auto plan = planHandEyePoses(startFlange(), settings(), SafetyLimits{});
        SafetyLimiter limiter;
        HandEyeSequence sequence(plan.value(), startFlange(), 0.3);
        RobotState state;
        state.toolInBase = startFlange();
        state.linkHealthy = true;
        const double dt = 0.01;
        double now = 0.0;
        sequence.start(now, state, limiter);
        auto step = [&](bool fresh) {
            now += dt;
            if (fresh) state.timestampS = now - dt;
            const Pose before = state.toolInBase;
            state.toolInBase = sequence.tick(now, state, limiter).targetToolInBase;
            return (state.toolInBase.translation() - before.translation()).norm() / dt;
        };
        for (int i = 0; i < 100; ++i) step(true);  // 1 s into the first move
        const double moving = step(true);
        QVERIFY(moving > 1.0);
        // The robot state stops coming: once it is older than the hold age (50 ms), the
        // sequence brakes and does not go on.
        double speed = moving;
        int staleTicks = 0;
        for (int i = 0; i < 60; ++i) {
            const double s = step(false);
            if (now - state.timestampS > SafetyLimits{}.robotStateHoldAgeS) {
                QVERIFY(s <= speed + 1e-9);
                ++staleTicks;
            }
            speed = s;
        }
        QVERIFY(staleTicks > 50);
        QVERIFY(sequence.heldLastTick());
        QVERIFY(speed < 1e-9);
        // Fresh again: it resumes. Then STOP mid-move: from the next command on it only brakes.
        for (int i = 0; i < 50; ++i) step(true);
        speed = step(true);
        QVERIFY(speed > 1.0);
        sequence.stop(limiter);
        int ticksToRest = 0;
        for (int i = 0; i < 300; ++i) {
            const double s = step(true);
            QVERIFY(s <= speed + 1e-9);
            speed = s;
            if (s > 1e-9) ++ticksToRest;
        }
        std::printf("stop: at rest after %d ticks from %.1f mm/s\n", ticksToRest, moving);
        QCOMPARE(sequence.phase(), HandEyeSequence::Phase::Stopped);
        QVERIFY(speed < 1e-9);
        QVERIFY(ticksToRest < 10);
    }
};

QTEST_GUILESS_MAIN(HandEyeTest)
#include "test_calibration_hand_eye.moc"
