#include "core/geometry/Pose.h"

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
};

QTEST_GUILESS_MAIN(TestGeometry)
#include "test_geometry.moc"
