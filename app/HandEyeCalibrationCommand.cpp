#include "app/HandEyeCalibrationCommand.h"

#include "app/CellConfiguration.h"
#include "app/CellFile.h"
#include "app/ExitCode.h"
#include "app/StereoCalibrationCommand.h"
#include "core/calibration/HandEyeCalibrationFile.h"
#include "core/calibration/HandEyePoseGenerator.h"
#include "core/calibration/HandEyeSampling.h"
#include "core/calibration/StereoCalibrationFile.h"
#include "core/runtime/ControlStage.h"
#include "drivers/sim/SimCell.h"

#include <cstdio>
#include <numbers>

namespace vgr::app {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kControlPeriodS = 0.01;
constexpr double kTimeoutS = 600.0;  // simulated: a plan of 20 poses takes about 150 s

int badInput(const std::string& message) {
    std::fprintf(stderr, "vgr-operator: --calibrate-hand-eye: %s\n", message.c_str());
    return kExitBadInput;
}

int failed(const std::string& message) {
    std::fprintf(stderr, "vgr-operator: hand-eye calibration failed: %s\n", message.c_str());
    return kExitStopped;
}

struct View {
    calib::StereoSample stereo;
    Pose flangeInBase = Pose::Identity();
};

void printTable(const calib::HandEyeResult& result) {
    std::printf("\n%-11s %10s %10s %12s %16s\n", "method", "AX-XB mm", "AX-XB deg", "at board mm",
                "reprojection px");
    for (std::size_t i = 0; i < result.solutions.size(); ++i) {
        const auto& s = result.solutions[i];
        const char* mark = static_cast<int>(i) == result.best ? "  <- best" : "";
        if (!s.ok()) {
            std::printf("%-11s failed: %s\n", toString(s.method), s.problem.c_str());
            continue;
        }
        char reprojection[32] = "-";
        if (s.reprojectionPx)
            std::snprintf(reprojection, sizeof reprojection, "%.4f", *s.reprojectionPx);
        std::printf("%-11s %10.3f %10.4f %12.3f %16s%s\n", toString(s.method), s.residualMm,
                    s.residualDeg, s.residualAtBoardMm, reprojection, mark);
    }
}

}  // namespace

int runHandEyeCalibration(const HandEyeCalibrationOptions& options) {
    const calib::CalibrationBoard board = calibrationBoard(options.board);
    if (auto s = calib::validate(board, "--board"); !s) return badInput(s.message());
    auto scene = sim::loadScene(options.scenario);
    if (!scene) return badInput("--scenario: " + scene.error());
    sim::SimCell cell(scene.value(), options.seed);
    AppOptions cellOptions;
    // The scene's simulated cell, configured as --scenario configures it: from its drivers.
    auto config = makeCellConfiguration(cellOptions, cellFromDriverUri("sim:" + options.scenario),
                                        cell.robot()->capabilities());
    if (!config) return badInput(config.error());
    std::optional<calib::StereoCalibration> stereo;
    if (!options.stereoCalibrationPath.empty()) {
        auto read = calib::readStereoCalibration(options.stereoCalibrationPath);
        if (!read) return badInput("--stereo: " + read.error());
        stereo = std::move(read).value();
    }

    auto robot = cell.robot();
    auto camera = cell.camera();
    if (Status s = robot->connect(); !s) {
        std::fprintf(stderr, "vgr-operator: robot: %s\n", s.message().c_str());
        return kExitDriverFailed;
    }
    if (Status s = robot->setEnabled(true); !s) {
        std::fprintf(stderr, "vgr-operator: robot: %s\n", s.message().c_str());
        return kExitDriverFailed;
    }
    const calib::BoardDetector detector(board);
    std::printf("Board: %s; scene %s\n", board.describe().c_str(), scene->name.c_str());

    // A first look from the start pose: where the board is, the point the tilts turn about.
    double now = 0.0;
    cell.advanceTo(now);
    if (Status s = camera->start(); !s) {
        std::fprintf(stderr, "vgr-operator: camera: %s\n", s.message().c_str());
        return kExitDriverFailed;
    }
    std::shared_ptr<const Frame> first;
    while (!first && now < 5.0) {
        now += kControlPeriodS;
        const auto frames = cell.advanceTo(now);
        if (!frames.empty()) first = frames.back();
    }
    camera->stop();
    if (!first) return failed("the camera delivered no frame");
    const Intrinsics nominal = camera->intrinsics();
    const cv::Mat lookK =
        stereo ? stereo->K1
               : calib::pinholeCameraMatrix(nominal.fx, nominal.fy, nominal.cx, nominal.cy);
    const cv::Mat lookD = stereo ? stereo->D1 : cv::Mat();
    const auto pivot =
        calib::boardCentreInCamera(board, detector.detect(first->left), lookK, lookD);
    if (!pivot)
        return failed("at the start pose, " + pivot.error() +
                      " (move the robot so that the left camera sees the whole board)");

    calib::HandEyePoseSettings settings;
    settings.pivotInFlange = pivot.value();
    settings.poseCount = options.poseCount;
    settings.moveSpeedMmS = 150.0;
    settings.moveAngularSpeedDegS = 20.0;
    const Pose start = robot->state().toolInBase;
    auto plan = calib::planHandEyePoses(start, settings, config->limits);
    if (!plan) return failed(plan.error());
    std::printf("Pose plan: %d of %zu poses accepted, pivot %.0f mm in front of the camera\n",
                plan->acceptedCount(), plan->poses.size(), pivot->norm());
    for (const auto& p : plan->poses)
        if (!p.accepted()) std::printf("  refused %s: %s\n", p.label.c_str(), p.refusal.c_str());

    // The moves, through the control stage and its safety limiter.
    PoseHistory poses;
    ControlStage control(config->gains, config->limits, config->control, poses);
    auto shared = std::make_shared<const calib::HandEyePosePlan>(plan.value());
    control.startCalibrationMoves(shared, robot->state(), now);
    std::vector<View> views;
    bool capturing = false;
    while (control.mode() == OperatorMode::Calibrating && now < kTimeoutS) {
        now += kControlPeriodS;
        const auto frames = cell.advanceTo(now);
        const RobotState state = robot->state();
        poses.push(state.timestampS, state.toolInBase);
        const CalibrationMotion& motion = control.calibrationMotion();
        if (motion.readyForSample()) {
            // The camera renders only while the robot stands still at a pose.
            if (!capturing) capturing = camera->start().ok();
            for (const auto& f : frames) {
                if (f->timestampS < motion.readySinceS) continue;
                View v;
                v.stereo.name = "pose " + std::to_string(motion.poseIndex + 1);
                v.stereo.leftSize = f->left.size();
                v.stereo.rightSize = f->right.size();
                v.stereo.left = detector.detect(f->left);
                v.stereo.right = detector.detect(f->right);
                v.flangeInBase = state.toolInBase;
                views.push_back(std::move(v));
                camera->stop();
                capturing = false;
                control.calibrationSampleTaken(now);
                break;
            }
        }
        const ControlOutput out = control.tick(now, robot->state(), nullptr);
        if (out.stopRobot) robot->stopNow();
        if (out.command) (void)robot->send(*out.command);
    }
    camera->stop();
    if (control.mode() == OperatorMode::Fault) return failed(control.statusText());
    if (control.mode() == OperatorMode::Calibrating)
        return failed("the moves did not finish within " + std::to_string(int(kTimeoutS)) + " s");
    std::printf("Visited %zu poses in %.1f simulated s; %llu commands limited\n", views.size(), now,
                static_cast<unsigned long long>(control.clampedCommands()));

    if (!stereo) {
        std::vector<calib::StereoSample> samples;
        for (const auto& v : views) samples.push_back(v.stereo);
        auto calibrated = calib::calibrateStereo(samples, detector);
        if (!calibrated) return failed("stereo calibration: " + calibrated.error());
        stereo = std::move(calibrated).value();
        std::printf(
            "Stereo calibration from these views: RMS %.4f px, epipolar RMS %.4f px, "
            "fx %.2f fy %.2f px, baseline %.3f mm\n",
            stereo->rms, stereo->epipolarRmsPx, stereo->K1.at<double>(0, 0),
            stereo->K1.at<double>(1, 1), stereo->baselineMm());
    }
    std::vector<calib::HandEyeSample> samples;
    for (const auto& v : views) {
        auto s =
            calib::makeHandEyeSample(board, v.stereo.left, v.flangeInBase, stereo->K1, stereo->D1);
        if (!s) {
            std::printf("  %s left out: %s\n", v.stereo.name.c_str(), s.error().c_str());
            continue;
        }
        samples.push_back(std::move(s).value());
    }
    auto result = calib::calibrateHandEye(samples, board, stereo->K1, stereo->D1);
    if (!result) return failed(result.error());
    printTable(result.value());
    const calib::HandEyeSolution& chosen = result->chosen();
    const Pose& m = chosen.cameraInFlange;
    const Eigen::Vector3d rpy = rpyFromRotation(m.linear()) / kDeg;
    std::printf(
        "\nChosen: %s (%zu samples). Camera in flange: position %.3f %.3f %.3f mm, "
        "roll pitch yaw %.4f %.4f %.4f deg\n",
        toString(chosen.method), samples.size(), m.translation().x(), m.translation().y(),
        m.translation().z(), rpy.x(), rpy.y(), rpy.z());
    // The simulated cell knows the mount it was built with: how far the calibration is off.
    const Pose& truth = scene->camera.mount;
    if (!truth.isApprox(Pose::Identity()))
        std::printf("Against the simulated cell's mount: %.3f mm, %.4f deg off\n",
                    (m.translation() - truth.translation()).norm(),
                    angularDistance(m.linear(), truth.linear()) / kDeg);
    if (Status s =
            calib::writeHandEyeCalibration(result.value(), samples.size(), options.outputPath);
        !s) {
        std::fprintf(stderr, "vgr-operator: %s\n", s.message().c_str());
        return kExitOutputFailed;
    }
    std::printf("Wrote %s\n", options.outputPath.c_str());
    return kExitFinished;
}

}  // namespace vgr::app
