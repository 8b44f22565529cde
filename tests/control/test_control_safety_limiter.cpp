// The safety limiter under attack: whatever goes in, nothing outside the limits comes out.
#include "core/control/SafetyLimiter.h"

#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace vgr;

namespace {

constexpr double kDt = 0.01;
constexpr double kTol = 1e-6;

SafetyLimits testLimits() {
    SafetyLimits l;
    l.workspaceMin = {-400.0, -300.0, 100.0};
    l.workspaceMax = {400.0, 300.0, 700.0};
    l.maxLinearSpeed = 250.0;
    l.maxAngularSpeed = 1.0;
    l.maxLinearAcceleration = 2000.0;
    l.maxAngularAcceleration = 10.0;
    l.maxLinearStepPerTick = 2.0;
    l.maxAngularStepPerTick = 0.008;
    return l;
}

// Checks one output against the previous one and the limits; returns a description on failure.
struct Checker {
    SafetyLimits l;
    Pose previous;
    Eigen::Vector3d previousV = Eigen::Vector3d::Zero();
    Eigen::Vector3d previousW = Eigen::Vector3d::Zero();

    QString check(const RobotCommand& out, double dt) {
        const Pose& p = out.targetToolInBase;
        if (!p.matrix().allFinite()) return "non-finite output";
        const Eigen::Vector3d t = p.translation();
        for (int i = 0; i < 3; ++i)
            if (t[i] < l.workspaceMin[i] - kTol || t[i] > l.workspaceMax[i] + kTol)
                return QString("outside the box on axis %1: %2").arg(i).arg(t[i]);
        if ((p.linear() * p.linear().transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-9)
            return "rotation is not orthonormal";
        const Eigen::Vector3d v = (t - previous.translation()) / dt;
        const Eigen::Vector3d w = rotationVector(p.linear() * previous.linear().transpose()) / dt;
        if (v.norm() > l.maxLinearSpeed + kTol) return QString("linear speed %1").arg(v.norm());
        if (w.norm() > l.maxAngularSpeed + kTol) return QString("angular speed %1").arg(w.norm());
        if ((v * dt).norm() > l.maxLinearStepPerTick + kTol) return "linear step";
        if ((w * dt).norm() > l.maxAngularStepPerTick + kTol) return "angular step";
        // Acceleration: a small slack for the wall clamp's rounding.
        if ((v - previousV).norm() / dt > l.maxLinearAcceleration * 1.001 + kTol)
            return QString("linear acceleration %1").arg((v - previousV).norm() / dt);
        if ((w - previousW).norm() / dt > l.maxAngularAcceleration * 1.001 + kTol)
            return QString("angular acceleration %1").arg((w - previousW).norm() / dt);
        previous = p;
        previousV = v;
        previousW = w;
        return {};
    }
};

Pose homePose() { return poseFromXyzRpy(0.0, 0.0, 400.0, std::numbers::pi, 0.0, 0.0); }

}  // namespace

class TestSafetyLimiter : public QObject {
    Q_OBJECT
  private slots:
    void hugeErrorsNaNAndOutOfBoxNeverLeaveTheLimits() {
        const SafetyLimits l = testLimits();
        SafetyLimiter limiter(l);
        limiter.reset(homePose());
        Checker checker{l, homePose()};
        std::mt19937 rng(42);
        std::uniform_real_distribution<double> huge(-1e5, 1e5);
        std::uniform_real_distribution<double> angle(-10.0, 10.0);
        std::uniform_int_distribution<int> kind(0, 5);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 20000; ++i) {
            RobotCommand c;
            c.timestampS = i * kDt;
            switch (kind(rng)) {
                case 0:  // far outside the box, wild orientation
                    c.targetToolInBase = poseFromXyzRpy(huge(rng), huge(rng), huge(rng), angle(rng),
                                                        angle(rng), angle(rng));
                    break;
                case 1:  // NaN somewhere
                    c.targetToolInBase = homePose();
                    c.targetToolInBase.translation()[i % 3] = nan;
                    break;
                case 2:  // infinite feed-forward
                    c.targetToolInBase = homePose();
                    c.velocityFeedForward[i % 6] = inf;
                    break;
                case 3:  // a corner outside the box
                    c.targetToolInBase =
                        poseFromXyzRpy(1e4, -1e4, -1e4, std::numbers::pi, 0.0, 0.0);
                    break;
                case 4:  // a non-rotation matrix
                    c.targetToolInBase.matrix().topLeftCorner<3, 3>() =
                        Eigen::Matrix3d::Constant(3.0);
                    break;
                default:  // a reasonable target
                    c.targetToolInBase =
                        poseFromXyzRpy(100.0, 50.0, 300.0, std::numbers::pi, 0.1, 0.2);
            }
            const RobotCommand out = limiter.limit(c, kDt);
            const QString problem = checker.check(out, kDt);
            QVERIFY2(problem.isEmpty(), qPrintable(QString("command %1: %2").arg(i).arg(problem)));
            QVERIFY(out.velocityFeedForward.allFinite());
        }
        QVERIFY(limiter.count(LimitReason::NonFinite) > 0);
        QVERIFY(limiter.count(LimitReason::Workspace) > 0);
        QVERIFY(limiter.count(LimitReason::LinearAcceleration) > 0);
        QVERIFY(limiter.clampedCommands() > 10000);
    }

    void brakesBeforeTheWallNotAtIt() {
        const SafetyLimits l = testLimits();
        SafetyLimiter limiter(l);
        limiter.reset(homePose());
        Checker checker{l, homePose()};
        RobotCommand c;
        c.targetToolInBase = homePose();
        double maxX = 0.0;
        for (int i = 0; i < 1000; ++i) {
            c.targetToolInBase.translation().x() += 10.0;  // a ramp that runs through the wall
            const RobotCommand out = limiter.limit(c, kDt);
            const QString problem = checker.check(out, kDt);
            QVERIFY2(problem.isEmpty(), qPrintable(problem));
            maxX = std::max(maxX, out.targetToolInBase.translation().x());
        }
        QVERIFY(maxX <= 400.0 + kTol);
        QVERIFY(maxX > 399.0);  // and it does get there
    }

    void erraticTickLengthsAndDroppedCommands() {
        // Dropped frames: the same command repeated; late ticks: dt from 0 to seconds, NaN.
        const SafetyLimits l = testLimits();
        SafetyLimiter limiter(l);
        limiter.reset(homePose());
        RobotCommand c;
        c.targetToolInBase = poseFromXyzRpy(300.0, 0.0, 400.0, std::numbers::pi, 0.0, 0.5);
        Pose previous = homePose();
        const double dts[] = {0.01, 0.0, -0.01, 5.0, std::nan(""), 1e-9, 0.004, 0.01};
        for (int i = 0; i < 400; ++i) {
            const RobotCommand out = limiter.limit(c, dts[i % 8]);
            const double step =
                (out.targetToolInBase.translation() - previous.translation()).norm();
            QVERIFY(step <= l.maxLinearStepPerTick + kTol);
            QVERIFY(angularDistance(out.targetToolInBase.linear(), previous.linear()) <=
                    l.maxAngularStepPerTick + kTol);
            previous = out.targetToolInBase;
        }
    }

    void nonFiniteHoldsTheLastSafeCommand() {
        SafetyLimiter limiter(testLimits());
        limiter.reset(homePose());
        RobotCommand nanCommand;
        nanCommand.targetToolInBase.translation().x() = std::nan("");
        const RobotCommand out = limiter.limit(nanCommand, kDt);
        QVERIFY(out.targetToolInBase.isApprox(homePose()));  // at rest: stays exactly put
        QVERIFY(limiter.lastReasons() & (1u << static_cast<int>(LimitReason::NonFinite)));
    }

    void operatorStopActsOnTheNextCommand() {
        const SafetyLimits l = testLimits();
        SafetyLimiter limiter(l);
        limiter.reset(homePose());
        RobotCommand c;
        c.targetToolInBase = homePose();
        for (int i = 0; i < 100; ++i) {  // cruise at full speed along y
            c.targetToolInBase.translation().y() = -250.0 + 2.5 * i;
            limiter.limit(c, kDt);
        }
        const double speedBefore = limiter.lastSent().velocityFeedForward.head<3>().norm();
        QVERIFY(speedBefore > 190.0);
        limiter.engageStop();
        c.targetToolInBase.translation().y() += 100.0;  // the servo still wants to go on
        const RobotCommand first = limiter.limit(c, kDt);
        // Within one period the command already decelerates at the maximum rate.
        const double speedAfter = first.velocityFeedForward.head<3>().norm();
        QVERIFY(std::abs(speedBefore - speedAfter - l.maxLinearAcceleration * kDt) < 1e-6);
        RobotCommand out = first;
        for (int i = 0; i < 20; ++i) out = limiter.limit(c, kDt);
        QCOMPARE(out.velocityFeedForward.norm(), 0.0);
        const Pose stopped = out.targetToolInBase;
        out = limiter.limit(c, kDt);
        QVERIFY(out.targetToolInBase.isApprox(stopped));
        QVERIFY(limiter.count(LimitReason::Stop) >= 22);
    }

    void limitsFromJson() {
        const auto ok = parseSafetyLimits(
            R"({"maxLinearSpeed": 120, "workspace": {"min": [-1, -2, 0], "max": [1, 2, 3]}})",
            "limits.json");
        QVERIFY2(ok.ok(), ok.error().c_str());
        QCOMPARE(ok->maxLinearSpeed, 120.0);
        QCOMPARE(ok->workspaceMax.y(), 2.0);
        const auto back = parseSafetyLimits(safetyLimitsToJson(ok.value()), "round trip");
        QVERIFY(back.ok());
        QCOMPARE(back->workspaceMin.y(), -2.0);
        const auto bad = parseSafetyLimits(R"({"maxLinearSpeed": -5})", "limits.json");
        QVERIFY(!bad.ok());
        QVERIFY2(bad.error().find("limits.json: maxLinearSpeed") != std::string::npos,
                 bad.error().c_str());
        const auto box = parseSafetyLimits(R"({"workspace": {"min": [5, 0, 0], "max": [1, 2, 3]}})",
                                           "limits.json");
        QVERIFY(!box.ok());
        QVERIFY2(box.error().find("workspace") != std::string::npos, box.error().c_str());
        // The one configuration reader: unknown keys are refused and every problem is told.
        const auto strict = parseSafetyLimits(
            R"({"maxLinearSped": 100, "observationHoldAgeS": "0.1", "robotStateStopAgeS": 0.01})",
            "limits.json");
        QVERIFY(!strict.ok());
        QCOMPARE(QString::fromStdString(strict.error()),
                 QString("limits.json: observationHoldAgeS: wrong type: expected a number, got a "
                         "string\n"
                         "limits.json: robotStateStopAgeS: out of range: must not be below "
                         "robotStateHoldAgeS\n"
                         "limits.json: maxLinearSped: unknown key (known keys here: "
                         "maxAngularAcceleration, maxAngularSpeed, maxAngularStepPerTick, "
                         "maxLinearAcceleration, maxLinearSpeed, maxLinearStepPerTick, "
                         "observationHoldAgeS, observationStopAgeS, predictionFollowMaxS, "
                         "robotStateHoldAgeS, robotStateStopAgeS, targetLossHoldS, "
                         "targetLossStopAfterS, workspace)"));
        SafetyLimiter limiter;
        SafetyLimits invalid;
        invalid.maxAngularSpeed = std::nan("");
        QVERIFY(!limiter.setLimits(invalid).ok());
        QCOMPARE(limiter.limits().maxAngularSpeed, SafetyLimits{}.maxAngularSpeed);
    }
};

QTEST_GUILESS_MAIN(TestSafetyLimiter)
#include "test_control_safety_limiter.moc"
