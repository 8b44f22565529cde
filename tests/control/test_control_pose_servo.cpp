// PoseServo: the error law, ambiguity handling, trust flags, and following a moving target with
// feed-forward and latency compensation against the TestPlant.
#include "core/control/PoseServo.h"

#include <QtTest>

#include "ClosedLoop.h"

#include <cmath>
#include <numbers>

using namespace vgr;
using namespace vgr::test;

namespace {

GainProfile proportional(double kp) {
    GainProfile g;
    for (PidGains& a : g.axes) a.kp = kp;
    return g;
}

Vector6d standoff(double z) {
    Vector6d s = Vector6d::Zero();
    s[2] = z;
    return s;
}

// Camera looking straight down (z = -Z of the base) from `height`.
Pose lookingDown(double x, double y, double height) {
    return poseFromXyzRpy(x, y, height, std::numbers::pi, 0.0, 0.0);
}

ServoInput staticInput(const Pose& targetInCamera) {
    ServoInput in;
    in.hasObservation = true;
    in.targetInCamera = targetInCamera;
    in.commandedToolInBase = lookingDown(0.0, 0.0, 300.0);
    in.measuredToolInBase = in.commandedToolInBase;
    return in;
}

struct FollowResult {
    double meanLagMm = 0.0;
    double maxLagMm = 0.0;
};

enum class Path { Ramp, Sinusoid, Circle };

FollowResult follow(const ServoOptions& options, Path path, bool withAcceleration = true) {
    const bool sinusoid = path != Path::Ramp;
    const auto target = [path](double t) {
        if (path == Path::Circle) {  // 500 mm/s on a 100 mm radius: the paper's loop at 5x speed
            const double w = 5.0;
            return poseFromXyzRpy(100.0 * std::cos(w * t), 100.0 * std::sin(w * t), 0.0,
                                  std::numbers::pi, 0.0, 0.0);
        }
        const double x = path == Path::Sinusoid ? 60.0 * std::sin(2.0 * std::numbers::pi * 0.5 * t)
                                                : 100.0 * t;  // mm
        return poseFromXyzRpy(x, 0.0, 0.0, std::numbers::pi, 0.0, 0.0);
    };
    TestPlant plant(PlantConfig{}, lookingDown(0.0, 0.0, 300.0), target);
    PoseServo servo(loadBuiltinGainProfile("default").value(), options);
    servo.setSetpoints(standoff(300.0));
    // The paper-tracking cell's limits (90 % of the simulated robot's), not the conservative
    // defaults: at 500 mm/s the default speed limit alone would leave the tool behind.
    SafetyLimits limits;
    limits.workspaceMin = Eigen::Vector3d(-1000.0, -1000.0, 0.0);
    limits.workspaceMax = Eigen::Vector3d(1000.0, 1000.0, 1200.0);
    limits.maxLinearSpeed = 900.0;
    limits.maxLinearAcceleration = 7200.0;
    limits.maxLinearStepPerTick = 9.0;
    SafetyLimiter limiter(limits);
    ClosedLoop loop(plant, servo, limiter);
    loop.setReportAcceleration(withAcceleration);
    // The ramp starts from rest: the lag is measured over the first 2 s, where a PID alone lags
    // (its integrator removes a ramp's lag only in the long run).
    loop.run(sinusoid ? 2.0 : 0.0);
    FollowResult r;
    int n = 0;
    for (int i = 0; i < (sinusoid ? 300 : 200); ++i) {
        loop.tick();
        const Eigen::Vector3d offset = plant.trueTargetInTool().translation();
        const double lag = path == Path::Circle ? offset.head<2>().norm() : std::abs(offset.x());
        r.meanLagMm += lag;
        r.maxLagMm = std::max(r.maxLagMm, lag);
        ++n;
    }
    r.meanLagMm /= n;
    return r;
}

}  // namespace

class TestPoseServo : public QObject {
    Q_OBJECT
  private slots:
    void errorsInTheToolFrame() {
        PoseServo servo(proportional(2.0),
                        ServoOptions{.feedForward = false, .latencyCompensation = false});
        servo.setSetpoints(standoff(300.0));
        ServoInput in = staticInput(poseFromXyzRpy(10.0, -5.0, 320.0, 0.0, 0.0, 0.0));
        const RobotCommand c = servo.update(in, 0.01);
        // Tool velocity (2 * (10, -5, 20)) in the tool frame; the tool looks down, so tool y and z
        // are base -y and -z.
        const Eigen::Vector3d expected =
            in.commandedToolInBase.translation() + Eigen::Vector3d(20.0, 10.0, -40.0) * 0.01;
        QVERIFY((c.targetToolInBase.translation() - expected).norm() < 1e-9);
        QVERIFY(std::abs(servo.measured()[0] - 10.0) < 1e-12);
        QVERIFY(angularDistance(c.targetToolInBase.linear(), in.commandedToolInBase.linear()) <
                1e-12);
    }

    void normalSignAndMajorAxisAmbiguity() {
        PoseServo servo(proportional(1.0),
                        ServoOptions{.feedForward = false, .latencyCompensation = false});
        servo.setSetpoints(standoff(300.0));
        // Normal toward the camera and the major axis nearly reversed: the same as a small yaw.
        const Pose flipped = poseFromXyzRpy(0.0, 0.0, 300.0, std::numbers::pi, 0.0, 0.0) *
                             poseFromXyzRpy(0.0, 0.0, 0.0, 0.0, 0.0, std::numbers::pi - 0.1);
        servo.update(staticInput(flipped), 0.01);
        QVERIFY2(servo.measured().tail<3>().norm() < 0.1 + 1e-9,
                 qPrintable(QString("rotation %1").arg(servo.measured().tail<3>().norm())));
        QVERIFY(std::abs(std::abs(servo.measured()[5]) - 0.1) < 1e-9);

        servo.update(staticInput(poseFromXyzRpy(0.0, 0.0, 300.0, 0.0, 0.0, std::numbers::pi - 0.2)),
                     0.01);
        QVERIFY(std::abs(servo.measured()[5] - (-0.2)) < 1e-9);  // the shorter way round
    }

    void rotatingAboutTheTargetKeepsItCentred() {
        PoseServo servo(proportional(1.0),
                        ServoOptions{.feedForward = false, .latencyCompensation = false});
        servo.setSetpoints(standoff(300.0));
        ServoInput in = staticInput(poseFromXyzRpy(0.0, 0.0, 300.0, 0.2, 0.0, 0.0));
        servo.update(in, 0.01);
        QVERIFY(std::abs(servo.loopOutput()[3] - 0.2) < 1e-12);  // roll toward the normal
        // Orbit: the camera also moves along +y so the centroid stays on the optical axis.
        RobotCommand c = servo.update(in, 0.01);
        const Pose moved = in.commandedToolInBase.inverse() * c.targetToolInBase;
        const Eigen::Vector3d centroid = moved.inverse() * Eigen::Vector3d(0.0, 0.0, 300.0);
        QVERIFY2(std::abs(centroid.y()) < 1e-3,
                 qPrintable(QString("centroid y %1").arg(centroid.y())));
    }

    void untrustedAxesAreHeld() {
        GainProfile g = proportional(2.0);
        g[Axis::Yaw].ki = 5.0;
        PoseServo servo(g, ServoOptions{.latencyCompensation = false});
        servo.setSetpoints(standoff(300.0));
        ServoInput in = staticInput(poseFromXyzRpy(5.0, 0.0, 300.0, 0.0, 0.0, 0.3));
        in.velocityValid = true;
        in.targetVelocityInCamera << 0.0, 0.0, 0.0, 0.0, 0.0, 0.5;
        for (int i = 0; i < 10; ++i) servo.update(in, 0.01);
        const double integral = servo.controller(Axis::Yaw).integral();
        in.trusted[static_cast<int>(Axis::Yaw)] = false;
        const RobotCommand c = servo.update(in, 0.01);
        QCOMPARE(servo.loopOutput()[5], 0.0);
        QCOMPARE(servo.controller(Axis::Yaw).integral(), integral);
        QVERIFY(std::abs(c.velocityFeedForward.tail<3>().norm()) < 1e-12);  // no yaw feed-forward
        QVERIFY(servo.loopOutput()[0] > 9.0);                               // x still works
    }

    void withoutObservationTheCommandHolds() {
        PoseServo servo(proportional(2.0));
        ServoInput in = staticInput(Pose::Identity());
        in.hasObservation = false;
        const RobotCommand c = servo.update(in, 0.01);
        QVERIFY(c.targetToolInBase.isApprox(in.commandedToolInBase));
        in.hasObservation = true;
        in.targetInCamera.translation().x() = std::nan("");
        QVERIFY(servo.update(in, 0.01).targetToolInBase.isApprox(in.commandedToolInBase));
    }

    void feedForwardAndLatencyCompensationRemoveTheLag() {
        const FollowResult none =
            follow({.feedForward = false, .latencyCompensation = false}, Path::Ramp);
        const FollowResult both =
            follow({.feedForward = true, .latencyCompensation = true}, Path::Ramp);
        qInfo(
            "ramp 100 mm/s: mean lag %.2f mm (PID alone), %.2f mm (feed-forward + latency "
            "compensation)",
            none.meanLagMm, both.meanLagMm);
        QVERIFY2(none.meanLagMm > 5.0,
                 "the PID alone must show its lag, else the test proves nothing");
        QVERIFY(both.meanLagMm < 0.2 * none.meanLagMm);
        QVERIFY(both.maxLagMm < 0.5 * none.maxLagMm);
    }

    // On a sinusoid the target accelerates all the time: the feed-forward does the bulk, and the
    // latency compensation helps only with the target's acceleration (without it, the
    // velocity of the image time arrives late and predicting position alone adds little).
    void feedForwardOnASinusoid() {
        const FollowResult none =
            follow({.feedForward = false, .latencyCompensation = false}, Path::Sinusoid);
        const FollowResult ff =
            follow({.feedForward = true, .latencyCompensation = false}, Path::Sinusoid);
        const FollowResult noAcceleration =
            follow({.feedForward = true, .latencyCompensation = true}, Path::Sinusoid, false);
        const FollowResult both =
            follow({.feedForward = true, .latencyCompensation = true}, Path::Sinusoid);
        qInfo(
            "sinusoid 60 mm 0.5 Hz: max lag %.2f mm (PID), %.2f (feed-forward), %.2f (+ latency "
            "compensation, velocity only), %.2f (with acceleration)",
            none.maxLagMm, ff.maxLagMm, noAcceleration.maxLagMm, both.maxLagMm);
        QVERIFY(ff.maxLagMm < 0.5 * none.maxLagMm);
        QVERIFY(noAcceleration.maxLagMm <= ff.maxLagMm * 1.05);
        QVERIFY(both.maxLagMm < 0.5 * noAcceleration.maxLagMm);
    }

    // A fast turn: the velocity of the image time points along an old tangent, so without the
    // acceleration the tool trails on a wider circle.
    void accelerationKeepsAFastTurn() {
        const FollowResult noAcceleration =
            follow({.feedForward = true, .latencyCompensation = true}, Path::Circle, false);
        const FollowResult both =
            follow({.feedForward = true, .latencyCompensation = true}, Path::Circle);
        qInfo(
            "circle 500 mm/s, radius 100 mm: mean offset %.2f mm (velocity only), %.2f mm (with "
            "acceleration)",
            noAcceleration.meanLagMm, both.meanLagMm);
        QVERIFY2(noAcceleration.meanLagMm > 5.0, "the turn must show the velocity-only lag");
        QVERIFY(both.meanLagMm < 0.5 * noAcceleration.meanLagMm);
    }
};

QTEST_GUILESS_MAIN(TestPoseServo)
#include "test_control_pose_servo.moc"
