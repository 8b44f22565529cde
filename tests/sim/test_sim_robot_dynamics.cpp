// The simulated robot: latency, speed and acceleration limits without overshoot, workspace
// clamping reported once per incident, non-finite commands rejected, stopNow, modes.

#include "drivers/sim/RobotDynamics.h"
#include "drivers/sim/SimCell.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace vgr;
using namespace vgr::sim;

namespace {

constexpr double kDt = 0.001;

RobotModel model() {
    RobotModel m;
    m.initialToolInBase = poseFromXyzRpy(500.0, 0.0, 700.0, std::numbers::pi, 0.0, 0.0);
    return m;
}

RobotCommand commandAt(const Pose& p, double t = 0.0) {
    RobotCommand c;
    c.timestampS = t;
    c.targetToolInBase = p;
    return c;
}

Scene smallScene() {
    Scene s;
    s.name = "robot-test";
    s.robot = model();
    return s;
}

}  // namespace

class RobotDynamicsTest : public QObject {
    Q_OBJECT
  private slots:
    void noMotionBeforeTheLatency() {
        SimCell cell(smallScene(), 1);
        auto robot = cell.robot();
        QCOMPARE(robot->state().mode, RobotMode::Disconnected);
        QVERIFY(!robot->send(commandAt(model().initialToolInBase)).ok());  // not connected
        QVERIFY(robot->connect().ok());
        QVERIFY(!robot->send(commandAt(model().initialToolInBase)).ok());  // not enabled
        QVERIFY(robot->setEnabled(true).ok());
        QCOMPARE(robot->state().mode, RobotMode::Idle);
        Pose target = model().initialToolInBase;
        target.translation().x() += 50.0;
        QVERIFY(robot->send(commandAt(target)).ok());
        cell.advanceTo(0.0295);
        QCOMPARE(robot->state().toolInBase.translation().x(), 500.0);
        QCOMPARE(robot->state().mode, RobotMode::Idle);
        cell.advanceTo(0.035);
        const double moved = robot->state().toolInBase.translation().x() - 500.0;
        QVERIFY2(moved > 0.0, qPrintable(QString::number(moved)));
        QCOMPARE(robot->state().mode, RobotMode::Moving);
        cell.advanceTo(2.0);
        QVERIFY(std::abs(robot->state().toolInBase.translation().x() - 550.0) < 0.01);
        QCOMPARE(robot->state().mode, RobotMode::Idle);
    }

    void translationRespectsLimitsWithoutOvershoot() {
        RobotDynamics d(model());
        Pose target = model().initialToolInBase;
        target.translation() += Eigen::Vector3d(240.0, -180.0, 0.0);  // 300 mm away, inside the box
        QVERIFY(d.submit(commandAt(target), 0.0).status.ok());
        const Eigen::Vector3d axis = Eigen::Vector3d(240.0, -180.0, 0.0).normalized();
        const RobotModel m = model();
        Eigen::Vector3d previousV = Eigen::Vector3d::Zero();
        double peakSpeed = 0.0, peakAccel = 0.0, maxProgress = 0.0;
        for (int i = 0; i < 3000; ++i) {
            d.step(i * kDt, kDt);
            const Eigen::Vector3d v = d.velocity().head<3>();
            peakSpeed = std::max(peakSpeed, v.norm());
            peakAccel = std::max(peakAccel, (v - previousV).norm() / kDt);
            previousV = v;
            maxProgress =
                std::max(maxProgress,
                         (d.pose().translation() - m.initialToolInBase.translation()).dot(axis));
        }
        qInfo("peak speed %.1f mm/s, peak accel %.0f mm/s2, max progress %.4f of 300 mm", peakSpeed,
              peakAccel, maxProgress);
        QVERIFY(peakSpeed <= m.maxLinearSpeedMmS + 1e-6);
        QVERIFY(peakSpeed > 0.95 * m.maxLinearSpeedMmS);  // it does use the speed it has
        QVERIFY(peakAccel <= m.maxLinearAccelMmS2 * (1.0 + 1e-9));
        QVERIFY(maxProgress <= 300.0 + 0.01);
        QVERIFY((d.pose().translation() - target.translation()).norm() < 0.01);
        QVERIFY(d.atRest());
    }

    void rotationRespectsLimitsWithoutOvershoot() {
        RobotDynamics d(model());
        const RobotModel m = model();
        Pose target = model().initialToolInBase;
        target.linear() =
            Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) * target.linear();
        QVERIFY(d.submit(commandAt(target), 0.0).status.ok());
        double peakW = 0.0, peakAlpha = 0.0, maxAngle = 0.0;
        Eigen::Vector3d previousW = Eigen::Vector3d::Zero();
        for (int i = 0; i < 3000; ++i) {
            d.step(i * kDt, kDt);
            const Eigen::Vector3d w = d.velocity().tail<3>();
            peakW = std::max(peakW, w.norm());
            peakAlpha = std::max(peakAlpha, (w - previousW).norm() / kDt);
            previousW = w;
            const Eigen::Vector3d turned =
                rotationVector(d.pose().linear() * m.initialToolInBase.linear().transpose());
            maxAngle = std::max(maxAngle, turned.z());
        }
        qInfo("peak angular speed %.3f rad/s, peak angular accel %.2f rad/s2, max angle %.6f rad",
              peakW, peakAlpha, maxAngle);
        QVERIFY(peakW <= m.maxAngularSpeedRadS + 1e-9);
        QVERIFY(peakAlpha <= m.maxAngularAccelRadS2 * (1.0 + 1e-9));
        QVERIFY(maxAngle <= std::numbers::pi / 2 + 1e-4);
        QVERIFY(angularDistance(d.pose().linear(), target.linear()) < 1e-4);
        // Translation untouched.
        QVERIFY((d.pose().translation() - m.initialToolInBase.translation()).norm() < 1e-9);
    }

    void feedForwardTracksAMovingTarget() {
        RobotDynamics d(model());
        const Eigen::Vector3d start = model().initialToolInBase.translation();
        const Eigen::Vector3d v(100.0, 0.0, 0.0);
        double lastError = 0.0;
        for (int i = 0; i < 2000; ++i) {
            const double t = i * kDt;
            if (i % 10 == 0) {  // a 100 Hz controller
                RobotCommand c = commandAt(model().initialToolInBase, t);
                c.targetToolInBase.translation() = start + v * t;
                c.velocityFeedForward.head<3>() = v;
                QVERIFY(d.submit(c, t).status.ok());
            }
            d.step(t, kDt);
            // The command in effect now was issued `latency` ago.
            const Eigen::Vector3d expected = start + v * std::max(0.0, t + kDt - model().latencyS);
            lastError = (d.pose().translation() - expected).norm();
        }
        qInfo("tracking error of a 100 mm/s ramp with feed-forward: %.3f mm", lastError);
        QVERIFY(lastError < 0.5);
    }

    void workspaceClampReportedOncePerIncident() {
        SimCell cell(smallScene(), 1);
        auto robot = cell.robot();
        QStringList reports;
        robot->setErrorHandler([&](const std::string& m) { reports << QString::fromStdString(m); });
        QVERIFY(robot->connect().ok());
        QVERIFY(robot->setEnabled(true).ok());
        Pose low = model().initialToolInBase;
        low.translation().z() = 20.0;  // below the box (z >= 100)
        for (int i = 0; i < 3; ++i) {
            QVERIFY(robot->send(commandAt(low)).ok());
            cell.advanceTo(0.01 * (i + 1));
        }
        QCOMPARE(robot->state().clampedCommands, std::uint64_t(3));
        QCOMPARE(reports.size(), 1);
        QVERIFY2(reports[0].contains("outside the workspace box"), qPrintable(reports[0]));
        QVERIFY(
            robot->send(commandAt(model().initialToolInBase)).ok());  // back inside: incident over
        QVERIFY(robot->send(commandAt(low)).ok());
        QCOMPARE(reports.size(), 2);
        QCOMPARE(robot->state().clampedCommands, std::uint64_t(4));
        cell.advanceTo(3.0);
        // It went to the clamped target, never below the box.
        QVERIFY(std::abs(robot->state().toolInBase.translation().z() - 100.0) < 0.01);
    }

    void nonFiniteCommandsRejected() {
        SimCell cell(smallScene(), 1);
        auto robot = cell.robot();
        QVERIFY(robot->connect().ok());
        QVERIFY(robot->setEnabled(true).ok());
        Pose bad = model().initialToolInBase;
        bad.translation().x() = std::nan("");
        const Status s = robot->send(commandAt(bad));
        QVERIFY(!s.ok());
        QVERIFY2(s.message().find("not finite") != std::string::npos, s.message().c_str());
        RobotCommand ff = commandAt(model().initialToolInBase);
        ff.velocityFeedForward[4] = std::numeric_limits<double>::infinity();
        QVERIFY(!robot->send(ff).ok());
        Pose sheared = model().initialToolInBase;
        sheared.linear()(0, 1) += 0.3;
        QVERIFY(!robot->send(commandAt(sheared)).ok());
        cell.advanceTo(1.0);
        QCOMPARE(robot->state().toolInBase.translation(), model().initialToolInBase.translation());
        QCOMPARE(robot->state().clampedCommands, std::uint64_t(0));
    }

    void stopNowBrakesAtTheLimitAndDisables() {
        SimCell cell(smallScene(), 1);
        auto robot = cell.robot();
        QVERIFY(robot->connect().ok());
        QVERIFY(robot->setEnabled(true).ok());
        Pose far = model().initialToolInBase;
        far.translation().x() += 600.0;
        QVERIFY(robot->send(commandAt(far)).ok());
        cell.advanceTo(0.2);  // cruising at the speed limit by now
        const RobotState cruising = robot->state();
        const double speed = cruising.toolVelocity.head<3>().norm();
        QVERIFY(speed > 900.0);
        Pose other = model().initialToolInBase;
        other.translation().y() += 100.0;
        QVERIFY(robot->send(commandAt(other)).ok());  // pending: must never run
        robot->stopNow();
        QVERIFY(!robot->state().enabled);
        QVERIFY(!robot->send(commandAt(other)).ok());
        double restAt = -1.0;
        for (int i = 1; i <= 400; ++i) {
            cell.advanceTo(0.2 + i * 0.001);
            if (restAt < 0 && robot->state().mode == RobotMode::Idle) restAt = i * 0.001;
        }
        const double expected = speed / model().maxLinearAccelMmS2;
        qInfo("stopped from %.0f mm/s in %.3f s (limit allows %.3f s)", speed, restAt, expected);
        QVERIFY(restAt > 0.0);
        QVERIFY(std::abs(restAt - expected) < 0.003);
        QVERIFY(std::abs(robot->state().toolInBase.translation().y()) < 1e-9);  // pending dropped
        const double braking =
            robot->state().toolInBase.translation().x() - cruising.toolInBase.translation().x();
        QVERIFY(std::abs(braking - speed * speed / (2.0 * model().maxLinearAccelMmS2)) < 3.0);
    }

    void approachSpeedIsContinuous() {
        // The tracker's speed law: continuous where the linear and braking parts meet.
        const double a = 8000.0;
        const double join = 0.8 * a * 0.02 * 0.02;
        const double below = RobotDynamics::approachSpeed(join * 0.999, 1e9, a);
        const double above = RobotDynamics::approachSpeed(join * 1.001, 1e9, a);
        QVERIFY(std::abs(above - below) < 0.01 * below);
        QCOMPARE(RobotDynamics::approachSpeed(1e6, 1000.0, a), 1000.0);
    }
};

QTEST_GUILESS_MAIN(RobotDynamicsTest)
#include "test_sim_robot_dynamics.moc"
