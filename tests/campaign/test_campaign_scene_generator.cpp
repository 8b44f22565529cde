// The campaign's scene generator: every scene it draws is one the simulator's parser accepts and
// a physical cell could run: the target (or both contour points) in view from the robot's start
// at the chosen standoff, the tool inside the workspace, and the drawn figures inside the
// issue's ranges (sizes 60-200 mm, 2-8 identical objects, tilt <= 30 deg, speed <= 300 mm/s,
// yaw rate <= 60 deg/s). The same seed and index draw the same scene.

#include "drivers/sim/Scene.h"
#include "drivers/sim/StereoRenderer.h"

#include <QtTest>

#include "tools/campaign/SceneGenerator.h"

#include <set>

using namespace vgr;
using namespace vgr::campaign;

namespace {

double parameter(const CampaignScene& s, const std::string& key) {
    for (const auto& p : s.parameters)
        if (p.key == key) return p.value;
    return std::nan("");
}

// Whether a base-frame point projects inside the initial image, `marginPx` in from its edges.
bool inInitialView(const sim::Scene& scene, const Eigen::Vector3d& pointMm, double marginPx) {
    const Intrinsics k = sim::intrinsicsOf(scene.camera);
    const Eigen::Vector3d c = scene.robot.initialToolInBase.inverse() * pointMm;
    if (c.z() <= 0.0) return false;
    const double u = k.fx * c.x() / c.z() + k.cx, v = k.fy * c.y() / c.z() + k.cy;
    return u >= marginPx && v >= marginPx && u <= k.width - 1 - marginPx &&
           v <= k.height - 1 - marginPx;
}

}  // namespace

class CampaignSceneGeneratorTest : public QObject {
    Q_OBJECT
  private slots:
    void everySceneIsValidAndInRange() {
        constexpr int kScenes = 400;
        std::set<std::string> classes;
        int contours = 0, discs = 0, twins = 0, occluded = 0;
        for (int i = 0; i < kScenes; ++i) {
            const CampaignScene s = generateScene(7, i);
            const auto parsed = sim::parseScene(s.scene.dump(), s.id);
            QVERIFY2(parsed.ok(), parsed.ok() ? "" : parsed.error().c_str());
            const sim::Scene& scene = parsed.value();
            classes.insert(s.sceneClass);
            const Eigen::Vector3d tool = scene.robot.initialToolInBase.translation();
            QVERIFY2((tool.array() >= scene.robot.workspaceMinMm.array()).all() &&
                         (tool.array() <= scene.robot.workspaceMaxMm.array()).all(),
                     s.id.c_str());
            if (s.contour) {
                ++contours;
                QVERIFY(scene.defaults.hasContour);
                QVERIFY2(inInitialView(scene, scene.defaults.contourStartMm, 20.0), s.id.c_str());
                QVERIFY2(inInitialView(scene, scene.defaults.contourEndMm, 20.0), s.id.c_str());
                QVERIFY(parameter(s, "tilt_deg") <= 30.0);
                continue;
            }
            const sim::SceneObject& target = scene.objects.front();
            QCOMPARE(target.name, std::string("target"));
            // In view, at the standoff, straight below the camera.
            const Eigen::Vector3d t =
                scene.robot.initialToolInBase.inverse() * target.pose.translation();
            QVERIFY2(std::abs(t.z() - s.standoffMm) < 1e-6 && t.head<2>().norm() < 1e-6,
                     s.id.c_str());
            QVERIFY(target.sizeMm.x() >= 60.0 && target.sizeMm.x() <= 200.0);
            QVERIFY(target.sizeMm.y() >= 60.0 && target.sizeMm.y() <= 200.0);
            if (target.shape == sim::ObjectShape::Disc) ++discs;
            const double identical = parameter(s, "twins");
            QVERIFY(identical >= 1.0 && identical <= 8.0);
            if (identical >= 2.0) ++twins;
            int copies = 0;
            for (const auto& o : scene.objects)
                copies += o.patternSeed == target.patternSeed && o.sizeMm == target.sizeMm &&
                          o.shape == target.shape;
            QCOMPARE(copies, static_cast<int>(identical));
            if (parameter(s, "occluders") > 0.0) ++occluded;
            QVERIFY(parameter(s, "tilt_deg") <= 30.0);
            QVERIFY2(s.peakSpeedMmS <= 300.0 * 1.02, s.id.c_str());
            QVERIFY2(parameter(s, "yaw_rate_deg_s") <= 60.0 * 1.05, s.id.c_str());
        }
        qInfo("%d scenes: %d contour, %d discs, %d with twins, %d occluded, %zu classes", kScenes,
              contours, discs, twins, occluded, classes.size());
        // Every part of the issue is drawn.
        QVERIFY(contours > 40 && discs > 40 && twins > 80 && occluded > 30);
    }

    void theSameSeedAndIndexDrawTheSameScene() {
        QCOMPARE(generateScene(11, 5).scene.dump(), generateScene(11, 5).scene.dump());
        QVERIFY(generateScene(11, 5).scene.dump() != generateScene(11, 6).scene.dump());
        QVERIFY(generateScene(11, 5).scene.dump() != generateScene(12, 5).scene.dump());
    }
};

QTEST_APPLESS_MAIN(CampaignSceneGeneratorTest)
#include "test_campaign_scene_generator.moc"
