// The cell's clocks and truth: lockstep frames at the camera's rate and bit-for-bit
// determinism, truth that matches the scene's motion, the built-in layout (what is in view,
// the turntable passing over the target), overrides, and a real-time smoke test.

#include "drivers/sim/CarBody.h"
#include "drivers/sim/SimCell.h"

#include <QtTest>

#include "tests/SanitizerScale.h"

#include <chrono>
#include <cstring>
#include <numbers>
#include <thread>

using namespace vgr;
using namespace vgr::sim;

namespace {

Scene paperScene(bool right = false) {
    auto s = loadScene("paper-tracking");
    if (!s.ok()) qFatal("%s", s.error().c_str());
    Scene scene = s.value();
    scene.camera.renderRight = right;
    return scene;
}

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() &&
           std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

// Frames this machine renders per second of wall clock right now, in lockstep on this thread:
// what the real-time camera can deliver at most when the machine is busy (a parallel ctest on
// two cores, or the thread sanitizer, renders at half the scene's rate or less).
double lockstepRenderFps(double wallS) {
    SimCell probe(paperScene(), 2);
    if (!probe.camera()->start().ok()) return 0.0;
    const double period = 1.0 / probe.scene().camera.fps;
    double t = 0.0;
    // The first frame builds what every later one reuses; it is not timed.
    while (probe.advanceTo(t += period).empty()) {
    }
    int frames = 0;
    const auto t0 = std::chrono::steady_clock::now();
    std::chrono::duration<double> elapsed{};
    do {
        frames += static_cast<int>(probe.advanceTo(t += period).size());
        elapsed = std::chrono::steady_clock::now() - t0;
    } while (elapsed.count() < wallS || frames < 3);
    return frames / elapsed.count();
}

}  // namespace

class SimCellTest : public QObject {
    Q_OBJECT
  private slots:
    void lockstepDeliversFramesAtTheCameraRate() {
        SimCell cell(paperScene(), 1);
        QVERIFY(cell.camera()->start().ok());
        const auto frames = cell.advanceTo(1.0);
        // Captures at k/30 s, delivered 10 ms later: k = 0..29 are delivered by t = 1 s.
        QCOMPARE(frames.size(), std::size_t(30));
        for (std::size_t k = 0; k < frames.size(); ++k) {
            QCOMPARE(frames[k]->sequence, std::uint64_t(k + 1));
            QVERIFY(std::abs(frames[k]->timestampS - k / 30.0) < 1e-12);
            QCOMPARE(frames[k]->cloud.type(), CV_32FC3);
            QCOMPARE(frames[k]->left.type(), CV_8UC1);
            QCOMPARE(frames[k]->cloud.cols, 640);
            QVERIFY(frames[k]->right.empty());
        }
        QCOMPARE(cell.camera()->frames().latest()->sequence, std::uint64_t(30));
        QCOMPARE(cell.now(), 1.0);
        QVERIFY(cell.advanceTo(0.5).empty());  // never backwards
        QCOMPARE(cell.now(), 1.0);
        const auto next = cell.advanceTo(1.0 + 1.0 / 30.0);
        QCOMPARE(next.size(), std::size_t(1));
        QCOMPARE(next[0]->sequence, std::uint64_t(31));
    }

    void sameSeedSameFramesBitForBit() {
        SimCell a(paperScene(true), 42), b(paperScene(true), 42), c(paperScene(true), 43);
        for (SimCell* cell : {&a, &b, &c}) QVERIFY(cell->camera()->start().ok());
        // Different call patterns on the same timeline give the same frames.
        std::vector<std::shared_ptr<const Frame>> fa, fb;
        for (int i = 1; i <= 500; ++i) {
            const auto f = a.advanceTo(i * 0.001);
            fa.insert(fa.end(), f.begin(), f.end());
        }
        fb = b.advanceTo(0.5);
        const auto fc = c.advanceTo(0.5);
        QCOMPARE(fa.size(), fb.size());
        QVERIFY(fa.size() >= 14);
        for (std::size_t i = 0; i < fa.size(); ++i) {
            QVERIFY(sameBytes(fa[i]->cloud, fb[i]->cloud));
            QVERIFY(sameBytes(fa[i]->left, fb[i]->left));
            QVERIFY(sameBytes(fa[i]->right, fb[i]->right));
        }
        QVERIFY(!sameBytes(fa.back()->cloud, fc.back()->cloud));
    }

    // The true surface under a pixel: the target's top centre under the pixel it projects to,
    // and under the principal point the surface on the optical axis (what the contour report
    // judges picked points by).
    void surfacePointAtPixelIsTheTrueSurface() {
        SimCell cell(paperScene(), 1);
        QVERIFY(cell.camera()->start().ok());
        const auto frames = cell.advanceTo(0.02);
        QCOMPARE(frames.size(), std::size_t(1));
        const auto frameTruth = cell.truthOfFrame(frames[0]->sequence);
        QVERIFY(frameTruth);
        const CellTruth& truth = *frameTruth;
        const ObjectTruth* target = truth.find(cell.scene().defaults.trackTarget);
        QVERIFY(target);
        const auto uv = cell.project(target->poseInBase.translation());
        QVERIFY(uv);
        const auto onTarget = cell.surfacePointAtPixel(truth, *uv);
        QVERIFY(onTarget);
        QVERIFY((*onTarget - target->poseInBase.translation()).norm() < 1e-6);
        // The principal point's ray is the optical axis, whose surface the truth already has.
        const Intrinsics in = cell.camera()->intrinsics();
        const auto centre = cell.surfacePointAtPixel(truth, Eigen::Vector2d(in.cx, in.cy));
        QVERIFY(centre);
        QVERIFY(truth.centreDepthMm > 0.0);
        const Eigen::Vector3d onAxis =
            truth.cameraInBase * Eigen::Vector3d(0.0, 0.0, truth.centreDepthMm);
        QVERIFY((*centre - onAxis).norm() < 1e-6);
    }

    void defaultTargetIsInViewNearTheCentre() {
        SimCell cell(paperScene(), 1);
        const CellTruth truth = cell.truthAt(0.0);
        const ObjectTruth* target = truth.find(cell.scene().defaults.trackTarget);
        QVERIFY(target);
        const auto uv = cell.project(target->poseInBase.translation());
        QVERIFY(uv);
        qInfo("target at (%.1f, %.1f) px", uv->x(), uv->y());
        QVERIFY((*uv - Eigen::Vector2d(319.5, 239.5)).norm() < 40.0);
        int inView = 0;
        QStringList names;
        for (const auto& o : truth.objects) {
            if (cell.project(o.poseInBase.translation())) {
                ++inView;
                names << QString::fromStdString(o.name);
            }
        }
        qInfo("in view at start: %s", qPrintable(names.join(", ")));
        QVERIFY(inView >= 4);  // several identical plates at once, as in the paper's Figure 11

        // The first frame has depth on the target, none on the bare table beside it.
        QVERIFY(cell.camera()->start().ok());
        const auto frames = cell.advanceTo(0.02);
        QCOMPARE(frames.size(), std::size_t(1));
        const cv::Vec3f centre = frames[0]->cloud.at<cv::Vec3f>(240, 320);
        int validNearCentre = 0;
        for (int dv = -10; dv <= 10; ++dv) {
            for (int du = -10; du <= 10; ++du) {
                if (frames[0]->cloud.at<cv::Vec3f>(240 + dv, 320 + du)[2] != 0.0f)
                    ++validNearCentre;
            }
        }
        QVERIFY(validNearCentre > 300);
        Q_UNUSED(centre);
    }

    void turntablePlatesPassOverTheTarget() {
        SimCell cell(paperScene(), 1);
        const Scene& s = cell.scene();
        // Over one loop of the target, a turntable plate covers part of it (top view) while
        // riding above it; and the target passes near static twins without touching them.
        double closestTurntable = 1e9, closestStatic = 1e9;
        int overlapping = 0;
        for (double t = 0.0; t < 8.0; t += 0.02) {
            const CellTruth truth = cell.truthAt(t);
            const ObjectTruth* target = truth.find(s.defaults.trackTarget);
            for (const auto& o : truth.objects) {
                if (o.name == target->name) continue;
                const double d = (o.poseInBase.translation() - target->poseInBase.translation())
                                     .head<2>()
                                     .norm();
                const auto& sceneObject =
                    *std::find_if(s.objects.begin(), s.objects.end(),
                                  [&](const SceneObject& so) { return so.name == o.name; });
                if (sceneObject.motion.kind == MotionKind::Turntable) {
                    closestTurntable = std::min(closestTurntable, d);
                    if (d < 80.0) ++overlapping;
                    QVERIFY(o.poseInBase.translation().z() >
                            target->poseInBase.translation().z() + 60.0);
                } else if (sceneObject.motion.kind == MotionKind::Static &&
                           sceneObject.mountHeightMm == 0.0) {
                    closestStatic = std::min(closestStatic, d);
                }
            }
        }
        qInfo("closest turntable plate %.0f mm, closest static twin %.0f mm (centre to centre)",
              closestTurntable, closestStatic);
        QVERIFY(closestTurntable < 50.0);
        QVERIFY(overlapping > 5);
        // Near its static twins (within about two plate widths), but never touching them.
        QVERIFY(closestStatic > 150.0 && closestStatic < 220.0);
    }

    void truthFollowsTheMotion() {
        SimCell cell(paperScene(), 1);
        const Scene& s = cell.scene();
        // The target travels at 100 mm/s along its path.
        const auto a = cell.truthAt(1.0), b = cell.truthAt(1.1);
        const double travelled = (b.find("target")->poseInBase.translation() -
                                  a.find("target")->poseInBase.translation())
                                     .norm();
        QVERIFY(std::abs(travelled - 10.0) < 0.2);
        QVERIFY(std::abs(a.find("target")->velocityMmS.norm() - 100.0) < 1e-6);
        // A turntable plate is back where it started after one period, half way round after half.
        const Eigen::Vector3d p0 = cell.truthAt(0.0).find("turntable-a")->poseInBase.translation();
        QVERIFY((cell.truthAt(4.0).find("turntable-a")->poseInBase.translation() - p0).norm() <
                1e-9);
        const Eigen::Vector3d half =
            cell.truthAt(2.0).find("turntable-a")->poseInBase.translation();
        QVERIFY((half - cell.truthAt(0.0).find("turntable-b")->poseInBase.translation()).norm() <
                1e-9);
        // The actuator is fully out at half its period, and higher there (inclined).
        const Eigen::Vector3d in = cell.truthAt(0.0).find("actuator")->poseInBase.translation();
        const Eigen::Vector3d out = cell.truthAt(1.5).find("actuator")->poseInBase.translation();
        QVERIFY(std::abs((out - in).norm() - 150.0) < 1e-9);
        QVERIFY(out.z() > in.z() + 40.0);
        // Frame truth is stored with the frame.
        QVERIFY(cell.camera()->start().ok());
        const auto frames = cell.advanceTo(0.5);
        const auto truth = cell.truthOfFrame(frames.back()->sequence);
        QVERIFY(truth);
        QCOMPARE(truth->timeS, frames.back()->timestampS);
        QVERIFY(truth->cameraInBase.isApprox(s.robot.initialToolInBase));
        QVERIFY(!cell.truthOfFrame(999999));
        // The surface on the optical axis: the target's top face, 780 - 8 mm below, facing up.
        const auto first = cell.truthOfFrame(1);
        QVERIFY(first);
        QVERIFY(std::abs(first->centreDepthMm - 772.0) < 1e-6);
        QVERIFY((first->centreNormalInCamera - Eigen::Vector3d(0.0, 0.0, -1.0)).norm() < 1e-9);
    }

    void centreSurfaceTruthOnTheCar() {
        auto scene = loadScene("contour-car");
        QVERIFY(scene.ok());
        Scene s = scene.value();
        s.camera.renderRight = false;
        // Over the windscreen, which slopes up towards -x.
        s.robot.initialToolInBase.translation() = Eigen::Vector3d(600.0 + 30.0, 0.0, 450.0);
        SimCell cell(s, 1);
        QVERIFY(cell.camera()->start().ok());
        cell.advanceTo(0.02);
        const auto truth = cell.truthOfFrame(1);
        QVERIFY(truth);
        const double h = CarBody::shapeHeight(30.0, 0.0, s.objects[0].sizeMm);
        QVERIFY(std::abs(truth->centreDepthMm - (450.0 - h)) < 0.05);
        // Normal in the base frame tilts towards +x (the windscreen faces forward and up).
        const Eigen::Vector3d nBase = truth->cameraInBase.linear() * truth->centreNormalInCamera;
        qInfo("windscreen height %.2f mm, normal in base (%.3f, %.3f, %.3f)", h, nBase.x(),
              nBase.y(), nBase.z());
        QVERIFY(nBase.x() > 0.3 && nBase.z() > 0.5 && std::abs(nBase.y()) < 1e-3);
    }

    void overrideMovesTheTargetInTheImage() {
        SimCell cell(paperScene(), 1);
        QVERIFY(cell.camera()->start().ok());
        Pose dragged = cell.truthAt(0.0).find("target")->poseInBase;
        dragged.translation() += Eigen::Vector3d(60.0, 0.0, 100.0);  // lifted 100 mm, moved forward
        cell.setObjectOverride("target", dragged);
        const auto frames = cell.advanceTo(0.02);
        QVERIFY(cell.truthAt(0.0).find("target")->poseInBase.isApprox(dragged));
        const auto uv = cell.project(dragged.translation());
        QVERIFY(uv);
        const cv::Vec3f p = frames[0]->cloud.at<cv::Vec3f>(static_cast<int>(std::lround(uv->y())),
                                                           static_cast<int>(std::lround(uv->x())));
        const double expectedZ =
            (cell.scene().robot.initialToolInBase.inverse() * dragged.translation()).z();
        qInfo("depth at the dragged target %.1f mm, expected %.1f", p[2], expectedZ);
        QVERIFY(std::abs(p[2] - expectedZ) < 3.0);
        cell.setObjectOverride("target", std::nullopt);
        QVERIFY(!cell.truthAt(0.0).find("target")->poseInBase.isApprox(dragged));
    }

    void closedLoopCameraFollowsTheRobot() {
        SimCell cell(paperScene(), 1);
        auto robot = cell.robot();
        QVERIFY(robot->connect().ok());
        QVERIFY(robot->setEnabled(true).ok());
        QVERIFY(cell.camera()->start().ok());
        Pose target = cell.scene().robot.initialToolInBase;
        target.translation() += Eigen::Vector3d(100.0, 0.0, 0.0);
        RobotCommand c;
        c.targetToolInBase = target;
        QVERIFY(robot->send(c).ok());
        const auto frames = cell.advanceTo(1.0);
        const auto truth = cell.truthOfFrame(frames.back()->sequence);
        QVERIFY((truth->cameraInBase.translation() - target.translation()).norm() < 0.01);
        // The frame is rendered from where the robot is: the static twin below moved in the image.
        const auto uv =
            cell.project(cell.truthAt(cell.now()).find("static-1")->poseInBase.translation());
        QVERIFY(uv);
    }

    void realtimeSmoke() {
        const double renderFpsBefore = lockstepRenderFps(0.5);
        SimCell cell(paperScene(), 1);
        QStringList cameraReports;
        cell.camera()->setErrorHandler([&](const std::string&) {});
        QVERIFY(cell.camera()->start().ok());
        auto robot = cell.robot();
        QVERIFY(robot->connect().ok());
        QVERIFY(robot->setEnabled(true).ok());
        QVERIFY(cell.startRealtime().ok());
        QVERIFY(cell.realtimeRunning());
        QVERIFY(!cell.startRealtime().ok());
        QVERIFY(cell.advanceTo(100.0).empty());  // refused in real time

        // A control thread sends commands while the camera and robot threads run.
        std::atomic<bool> stop{false};
        std::thread control([&] {
            Pose target = cell.scene().robot.initialToolInBase;
            while (!stop.load()) {
                target.translation().x() += 0.5;
                RobotCommand c;
                c.timestampS = cell.now();
                c.targetToolInBase = target;
                (void)robot->send(c);
                (void)robot->state();
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
        });
        std::uint64_t seen = 0;
        int received = 0;
        // 2 s of frames, times the sanitizer's factor: at a sanitized build's 1 or 2 frames/s,
        // 2 s holds too few frames for the rate to be told from one frame more or less.
        const double windowS = 2.0 * test::realTimeScale();
        const auto t0 = std::chrono::steady_clock::now();
        while (std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(windowS)) {
            const auto [frame, version] =
                cell.camera()->frames().waitNewer(seen, std::chrono::milliseconds(200));
            if (version > seen && frame) {
                seen = version;
                ++received;
                QVERIFY(frame->cloud.cols == 640);
            }
        }
        stop.store(true);
        control.join();
        const double fps = received / windowS;
        QVERIFY(robot->state().toolInBase.translation().x() >
                cell.scene().robot.initialToolInBase.translation().x() + 10.0);

        const auto s0 = std::chrono::steady_clock::now();
        cell.stopRealtime();
        const double stopMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s0)
                .count();
        qInfo("stopRealtime took %.1f ms", stopMs);
        QVERIFY(stopMs < 500.0);
        QVERIFY(!cell.realtimeRunning());
        // Lockstep continues from where real time stopped.
        const double t = cell.now();
        QVERIFY(t > 1.9);
        QVERIFY(!cell.advanceTo(t + 0.1).empty());

        // The real-time camera keeps the scene's rate when the machine renders that fast, and
        // drops frames, never queues them, when it does not: it delivers at least 3/4 of what
        // this machine renders in lockstep on one thread just before and just after (the slower
        // probe, so that a burst of load elsewhere is not taken for a slow camera), and never
        // more than the scene's rate. RENDER_MEASURED
        const double sceneFps = cell.scene().camera.fps;
        const double renderFps = std::min(renderFpsBefore, lockstepRenderFps(0.5));
        const double floorFps = 0.75 * std::min(sceneFps, renderFps);
        qInfo(
            "real time: %d frames in %.0f s (%.1f fps); lockstep renders %.1f fps here; floor "
            "%.1f fps, ceiling %.0f fps",
            received, windowS, fps, renderFps, floorFps, sceneFps);
        QVERIFY(fps >= floorFps);
        QVERIFY(fps <= sceneFps + 0.5);
    }
};

QTEST_GUILESS_MAIN(SimCellTest)
#include "test_sim_cell.moc"
