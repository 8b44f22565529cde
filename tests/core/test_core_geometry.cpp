#include "core/geometry/Pose.h"
#include "core/geometry/SteadyTurn.h"

#include <QtTest>

#include <numbers>

using namespace vgr;

class TestGeometry : public QObject {
    Q_OBJECT
  private slots:
    void rpyRoundTrip() {
        const double cases[][3] = {{0.1, -0.2, 0.3}, {-1.0, 0.5, 2.9}, {0.0, 0.0, -3.0}};
        for (const auto& c : cases) {
            const Eigen::Vector3d rpy = rpyFromRotation(rotationFromRpy(c[0], c[1], c[2]));
            QVERIFY(std::abs(rpy[0] - c[0]) < 1e-9);
            QVERIFY(std::abs(rpy[1] - c[1]) < 1e-9);
            QVERIFY(std::abs(rpy[2] - c[2]) < 1e-9);
        }
    }
    void yawIsAboutZ() {
        const Pose p = poseFromXyzRpy(1, 2, 3, 0, 0, std::numbers::pi / 2);
        const Eigen::Vector3d x = p.linear() * Eigen::Vector3d::UnitX();
        QVERIFY((x - Eigen::Vector3d::UnitY()).norm() < 1e-12);
        QCOMPARE(p.translation().z(), 3.0);
    }
    void vectorRoundTrip() {
        Vector6d v;
        v << 10, -20, 30, 0.3, -0.4, 1.2;
        QVERIFY((poseToVector(poseFromVector(v)) - v).norm() < 1e-9);
    }
    void wrap() {
        QVERIFY(std::abs(wrapAngle(3 * std::numbers::pi / 2) + std::numbers::pi / 2) < 1e-12);
        QVERIFY(std::abs(wrapAngle(-3 * std::numbers::pi / 2) - std::numbers::pi / 2) < 1e-12);
        QCOMPARE(wrapAngle(std::numbers::pi), std::numbers::pi);
    }
    void angularDistanceOfKnownRotation() {
        const Eigen::Matrix3d a = rotationFromRpy(0, 0, 0);
        const Eigen::Matrix3d b = rotationFromRpy(0.25, 0, 0);
        QVERIFY(std::abs(angularDistance(a, b) - 0.25) < 1e-12);
    }
    void finiteness() {
        Pose p = Pose::Identity();
        QVERIFY(isFinite(p));
        p.translation().x() = std::nan("");
        QVERIFY(!isFinite(p));
    }
    // A quarter of a circle of radius r = v / w: the point ends r to the side and r ahead, moving
    // at right angles to where it started; the part of v along the axis climbs a helix.
    void steadyTurnFollowsItsCircle() {
        const double w = std::numbers::pi / 2.0;  // rad/s: a quarter turn in 1 s
        const double r = 100.0 / w;
        const vgr::TurnMotion t =
            vgr::turnAtSteadyRate({100.0, 0.0, 20.0}, Eigen::Vector3d::UnitZ(), w, 1.0);
        QVERIFY((t.displacement - Eigen::Vector3d(r, r, 20.0)).norm() < 1e-9);
        QVERIFY((t.velocity - Eigen::Vector3d(0.0, 100.0, 20.0)).norm() < 1e-9);
        const vgr::TurnMotion straight =
            vgr::turnAtSteadyRate({100.0, 0.0, 0.0}, Eigen::Vector3d::UnitZ(), 0.0, 0.5);
        QVERIFY((straight.displacement - Eigen::Vector3d(50.0, 0.0, 0.0)).norm() < 1e-12);
        QVERIFY((straight.velocity - Eigen::Vector3d(100.0, 0.0, 0.0)).norm() < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestGeometry)
#include "test_core_geometry.moc"
