// The control stage attacked: stale data, NaN, huge errors, lost targets and operator stops.
// Whatever it is fed, nothing leaves it that the limits forbid, and a stale or missing
// measurement never moves the robot.

#include "core/control/PidGains.h"
#include "core/runtime/ControlStage.h"

#include <QtTest>

#include <numbers>

using namespace vgr;

namespace {

constexpr double kTick = 0.01;

Pose lookingDown(double x, double y, double z) {
    return poseFromXyzRpy(x, y, z, std::numbers::pi, 0, 0);
}

struct Rig {
    PoseHistory history;
    SafetyLimits limits;
    ControlSettings settings;
    std::unique_ptr<ControlStage> stage;
    RobotState robot;
    double now = 1.0;

    Rig() {
        auto gains = loadBuiltinGainProfile("default");
        if (!gains) qFatal("default gains: %s", gains.error().c_str());
        stage = std::make_unique<ControlStage>(gains.value(), limits, settings, history);
        robot.mode = RobotMode::Idle;
        robot.enabled = true;
        robot.linkHealthy = true;
        robot.toolInBase = lookingDown(0, 0, 600);
        robot.timestampS = now;
        history.push(now - 1.0, robot.toolInBase);
        history.push(now, robot.toolInBase);
    }
    std::shared_ptr<const TargetObservation> observation(
        double dx, double dy, double ageS, TargetStatus status = TargetStatus::Locked) {
        auto obs = std::make_shared<TargetObservation>();
        obs->status = status;
        obs->reason = status == TargetStatus::Locked ? "" : "test";
        obs->frameSequence = static_cast<std::uint64_t>(now * 1000);
        obs->timestampS = now - ageS;
        obs->pose = poseFromXyzRpy(dx, dy, 600, std::numbers::pi, 0, 0);
        obs->quality.trusted.fill(true);
        obs->quality.identityConfidence = 1.0;
        return obs;
    }
    // Ticks with the robot following the command exactly (ideal plant).
    ControlOutput tick(const std::shared_ptr<const TargetObservation>& obs) {
        now += kTick;
        robot.timestampS = now;
        history.push(now, robot.toolInBase);
        ControlOutput out = stage->tick(now, robot, obs);
        if (out.command) robot.toolInBase = out.command->targetToolInBase;
        return out;
    }
};

}  // namespace

class TestControlStage : public QObject {
    Q_OBJECT
  private slots:
    // Where tracking holds a target across the optical axis: on it while the target fits beside
    // the left image's band with no stereo partner, else right of it just enough, at most half
    // the baseline. The paper's plate (120 x 100 mm, radius 78.1 mm), 640 x 480, f 1000, 90 mm.
    void trackingHoldsTheTargetWhereBothCamerasSeeIt() {
        const Intrinsics cam;
        const double r = 0.5 * std::hypot(120.0, 100.0);
        QCOMPARE(trackingCentreXMm(cam, 600.0, r), 0.0);  // needs -23.6 mm: on the axis
        QVERIFY(std::abs(trackingCentreXMm(cam, 400.0, r) - (90.0 + r - 319.5 * 0.4)) < 1e-9);
        QCOMPARE(trackingCentreXMm(cam, 250.0, r), 45.0);   // capped at the stereo centre line
        QCOMPARE(trackingCentreXMm(cam, 400.0, 0.0), 0.0);  // size not known yet
        // The same field of view at twice the resolution holds it at the same place.
        Intrinsics fine = cam;
        fine.width = 1280;
        fine.height = 960;
        fine.fx = fine.fy = 2000.0;
        fine.cx = 639.0;
        QVERIFY(std::abs(trackingCentreXMm(fine, 400.0, r) - trackingCentreXMm(cam, 400.0, r)) <
                0.1);
    }
    void idleSendsNothing() {
        Rig rig;
        for (int i = 0; i < 10; ++i) QVERIFY(!rig.tick(rig.observation(10, 0, 0.03)).command);
    }
    void tracksTowardTheTarget() {
        Rig rig;
        rig.stage->startTracking(rig.robot, rig.now);
        for (int i = 0; i < 300; ++i) {
            // The target is fixed in the base frame at (20, -10); the camera sees it relative.
            const Eigen::Vector3d t = rig.robot.toolInBase.inverse() * Eigen::Vector3d(20, 10, 0);
            auto out = rig.tick(rig.observation(t.x(), t.y(), 0.03));
            QVERIFY(out.command);
        }
        const Eigen::Vector3d p = rig.robot.toolInBase.translation();
        QVERIFY2(std::abs(p.x() - 20) < 1.0 && std::abs(p.y() - 10) < 1.0,
                 qPrintable(QString("tool at %1 %2").arg(p.x()).arg(p.y())));
    }
    void nanNeverMovesTheRobot() {
        Rig rig;
        rig.stage->startTracking(rig.robot, rig.now);
        const Eigen::Vector3d start = rig.robot.toolInBase.translation();
        for (int i = 0; i < 50; ++i) {
            auto obs = std::const_pointer_cast<TargetObservation>(rig.observation(10, 0, 0.03));
            obs->pose.translation().x() = std::nan("");
            auto out = rig.tick(obs);
            if (out.command) {
                QVERIFY(isFinite(out.command->targetToolInBase));
                QVERIFY((out.command->targetToolInBase.translation() - start).norm() < 1e-6);
            }
        }
    }
    void staleObservationHoldsThenStops() {
        Rig rig;
        rig.stage->startTracking(rig.robot, rig.now);
        const Eigen::Vector3d start = rig.robot.toolInBase.translation();
        // The same observation, getting older every tick: hold (never moves) then stop.
        auto obs = rig.observation(50, 0, 0.2);
        bool stopped = false;
        for (int i = 0; i < 150 && !stopped; ++i) {
            auto out = rig.tick(obs);
            if (out.command)
                QVERIFY((out.command->targetToolInBase.translation() - start).norm() < 1e-6);
            stopped = out.stopRobot;
        }
        QVERIFY(stopped);
        QVERIFY(rig.stage->watchdogHolds() > 0);
        QCOMPARE(rig.stage->mode(), OperatorMode::Fault);
        QVERIFY(!rig.tick(rig.observation(50, 0, 0.01)).command);  // stays stopped
    }
    // Contours run at their own, closer set distance (the windscreen swing from 600 mm drove the
    // arm into its speed limit); tracking and step tests keep theirs.
    void contoursRunAtTheirOwnDistance() {
        Rig rig;
        ContourPath path;
        path.startMm = Eigen::Vector3d(0, 0, 0);
        path.endMm = Eigen::Vector3d(100, 0, 0);
        rig.stage->startContour(path, rig.robot, rig.now);
        QCOMPARE(rig.stage->servo().setpoints()[2], rig.settings.contourStandoffMm);
        rig.stage->startTracking(rig.robot, rig.now);
        QCOMPARE(rig.stage->servo().setpoints()[2], rig.settings.standoffMm);
        QVERIFY(rig.settings.contourStandoffMm < rig.settings.standoffMm);
    }
    // A camera too slow for the hold age: every observation arrives 0.2 s old. The stage
    // holds and says how often and why; fresh observations clear it within about a second.
    void frequentHoldsAreSummarisedForTheOperator() {
        Rig rig;
        rig.stage->startTracking(rig.robot, rig.now);
        for (int i = 0; i < 100; ++i) rig.tick(rig.observation(0, 0, 0.2));
        const HoldSummary late = rig.stage->holds();
        qInfo("0.2 s old observations: held %.0f %% of the ticks, data %.0f ms old, limit %.0f ms",
              100 * late.fraction, late.lastAgeMs, late.limitMs);
        QVERIFY(late.fraction > 0.6);
        QVERIFY(!late.robotState);
        QVERIFY(std::abs(late.lastAgeMs - 1000.0 * (0.2 + kTick)) < 1.0);  // made, then a tick
        QCOMPARE(late.limitMs, 1000.0 * rig.limits.observationHoldAgeS);
        QCOMPARE(rig.stage->mode(), OperatorMode::Tracking);  // held, not stopped
        for (int i = 0; i < 300; ++i) rig.tick(rig.observation(0, 0, 0.02));
        QVERIFY2(rig.stage->holds().fraction < 0.05,
                 qPrintable(QString::number(rig.stage->holds().fraction)));
        rig.stage->startTracking(rig.robot, rig.now);
        QCOMPARE(rig.stage->holds().fraction, 0.0);
    }
    // Frames keep coming but measure nothing (a contour run off the surface onto the plain
    // table): the stop says what was missing, not that the camera went quiet.
    void freshFramesThatMeasureNothingSayWhy() {
        Rig rig;
        rig.stage->startTracking(rig.robot, rig.now);
        bool stopped = false;
        for (int i = 0; i < 150 && !stopped; ++i) {
            auto obs = std::make_shared<TargetObservation>(
                *rig.observation(0, 0, 0.02, TargetStatus::NoTarget));
            obs->reason = "no depth under the image centre: no valid points";
            stopped = rig.tick(obs).stopRobot;
        }
        QVERIFY(stopped);
        const std::string status = rig.stage->statusText();
        QVERIFY2(status.find("no depth under the image centre") != std::string::npos,
                 status.c_str());
        QVERIFY2(status.find("no fresh observation") == std::string::npos, status.c_str());
    }
    void staleRobotStateStops() {
        Rig rig;
        rig.stage->startTracking(rig.robot, rig.now);
        bool stopped = false;
        for (int i = 0; i < 60 && !stopped; ++i) {
            rig.now += kTick;  // the robot state is never refreshed
            stopped = rig.stage->tick(rig.now, rig.robot, rig.observation(5, 0, 0.02)).stopRobot;
        }
        QVERIFY(stopped);
        QVERIFY(rig.stage->statusText().find("robot state") != std::string::npos);
    }
    void hugeErrorsStayWithinLimits() {
        Rig rig;
        rig.stage->startTracking(rig.robot, rig.now);
        Eigen::Vector3d last = rig.robot.toolInBase.translation();
        double lastSpeed = 0.0;
        for (int i = 0; i < 200; ++i) {
            auto out = rig.tick(rig.observation(1e6, -1e6, 0.02));
            QVERIFY(out.command);
            const Eigen::Vector3d p = out.command->targetToolInBase.translation();
            const double step = (p - last).norm();
            QVERIFY(step <= rig.limits.maxLinearStepPerTick + 1e-9);
            const double speed = step / kTick;
            QVERIFY(speed <= rig.limits.maxLinearSpeed + 1e-6);
            QVERIFY(std::abs(speed - lastSpeed) / kTick <=
                    rig.limits.maxLinearAcceleration * 1.01 + 1e-6);
            QVERIFY((p.array() >= rig.limits.workspaceMin.array() - 1e-9).all());
            QVERIFY((p.array() <= rig.limits.workspaceMax.array() + 1e-9).all());
            last = p;
            lastSpeed = speed;
        }
        QVERIFY(rig.stage->clampedCommands() > 0);
    }
    void lostTargetHoldsThenStops() {
        Rig rig;
        rig.stage->startTracking(rig.robot, rig.now);
        const Eigen::Vector3d start = rig.robot.toolInBase.translation();
        bool stopped = false;
        int ticks = 0;
        while (!stopped && ticks < 400) {
            ++ticks;
            auto out = rig.tick(rig.observation(30, 0, 0.02, TargetStatus::Occluded));
            if (out.command)
                QVERIFY((out.command->targetToolInBase.translation() - start).norm() < 1e-6);
            stopped = out.stopRobot;
        }
        QVERIFY(stopped);
        QCOMPARE(rig.stage->mode(), OperatorMode::TargetLost);
        // It waited the configured time (2 s) before stopping, and not much longer.
        QVERIFY(ticks * kTick >= rig.limits.targetLossStopAfterS - 0.02);
        QVERIFY(ticks * kTick <= rig.limits.targetLossStopAfterS + 0.1);
    }
    void ambiguousNeverMoves() {
        Rig rig;
        rig.stage->startTracking(rig.robot, rig.now);
        const Eigen::Vector3d start = rig.robot.toolInBase.translation();
        for (int i = 0; i < 30; ++i) {
            auto out = rig.tick(rig.observation(30, 0, 0.02, TargetStatus::Ambiguous));
            if (out.command)
                QVERIFY((out.command->targetToolInBase.translation() - start).norm() < 1e-6);
        }
    }
    void operatorStopSendsNoMotion() {
        Rig rig;
        rig.stage->startTracking(rig.robot, rig.now);
        for (int i = 0; i < 20; ++i) rig.tick(rig.observation(40, 0, 0.02));
        rig.stage->operatorStop();
        QCOMPARE(rig.stage->mode(), OperatorMode::Idle);
        for (int i = 0; i < 20; ++i) QVERIFY(!rig.tick(rig.observation(40, 0, 0.02)).command);
    }
    void stepTestRecordsAndFinishes() {
        Rig rig;
        rig.stage->startTracking(rig.robot, rig.now);
        rig.stage->startStepTest(Axis::X, 20.0, 1.5, rig.robot, rig.now);
        const Eigen::Vector3d target(0, 0, 0);
        for (int i = 0; i < 300; ++i) {
            const Eigen::Vector3d t = rig.robot.toolInBase.inverse() * target;
            rig.tick(rig.observation(t.x(), t.y(), 0.0));
            rig.stage->refreshSnapshots(rig.now);
        }
        auto run = rig.stage->stepRun();
        QVERIFY(run);
        QVERIFY(run->complete);
        QVERIFY(run->samples.size() > 100);
        QVERIFY(run->metrics.valid);
        QVERIFY(std::abs(run->samples.back().measured - 20.0) < 1.0);
    }

    // Calibration motion: a plan of one far pose is driven within the limits, needs no camera,
    // holds there; a robot state that stays stale stops it as in every mode; another mode ends
    // it.
    void calibrationMovesStayWithinLimitsAndStopOnStaleState() {
        Rig rig;
        auto plan = std::make_shared<calib::HandEyePosePlan>();
        calib::PlannedPose far;
        far.flangeInBase = lookingDown(300, 0, 600);
        far.moveDurationS = 0.1;  // far too fast: the limiter holds it to the speed limit
        plan->poses.push_back(far);
        rig.stage->startCalibrationMoves(plan, rig.robot, rig.now);
        QCOMPARE(rig.stage->mode(), OperatorMode::Calibrating);
        Pose previous = rig.robot.toolInBase;
        double fastest = 0.0;
        for (int i = 0; i < 300; ++i) {
            const ControlOutput out = rig.tick(nullptr);
            QVERIFY(out.command.has_value());
            fastest = std::max(
                fastest,
                (rig.robot.toolInBase.translation() - previous.translation()).norm() / kTick);
            previous = rig.robot.toolInBase;
        }
        QVERIFY2(fastest <= rig.limits.maxLinearSpeed * 1.001,
                 qPrintable(QString("%1 mm/s").arg(fastest)));
        QVERIFY((rig.robot.toolInBase.translation() - far.flangeInBase.translation()).norm() < 0.5);
        QVERIFY(rig.stage->calibrationMotion().readyForSample());

        bool stopped = false;
        for (int i = 0; i < 60 && !stopped; ++i) {
            rig.now += kTick;  // the robot state is never refreshed
            stopped = rig.stage->tick(rig.now, rig.robot, nullptr).stopRobot;
        }
        QVERIFY(stopped);
        QCOMPARE(rig.stage->mode(), OperatorMode::Fault);
        QCOMPARE(rig.stage->calibrationMotion().phase, calib::HandEyeSequence::Phase::Stopped);

        rig.stage->startCalibrationMoves(plan, rig.robot, rig.now);
        rig.tick(nullptr);
        rig.stage->startTracking(rig.robot, rig.now);
        QCOMPARE(rig.stage->calibrationMotion().phase, calib::HandEyeSequence::Phase::Stopped);
        QCOMPARE(rig.stage->calibrationMotion().planId, std::uint64_t(2));
    }
};

QTEST_GUILESS_MAIN(TestControlStage)
#include "test_core_control_stage.moc"
