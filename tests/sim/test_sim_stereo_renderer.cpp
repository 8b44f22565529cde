// The simulated stereo camera against known geometry: points on a plate lie on its plane within
// the stereo noise, noise grows with z^2, untextured surfaces and depth edges give holes,
// false matches lie far behind the scene, the plate appears where its pose projects.

#include "drivers/sim/Scene.h"
#include "drivers/sim/StereoRenderer.h"

#include <QtTest>

#include <Eigen/Eigenvalues>
#include <opencv2/core.hpp>

#include <chrono>
#include <cmath>
#include <numbers>

using namespace vgr;
using namespace vgr::sim;

namespace {

constexpr double kPi = std::numbers::pi;

// Looking straight down from `heightMm` above (x, y); image right = base -y, image up = base +x.
Pose downLookingCamera(double x, double y, double heightMm) {
    return poseFromXyzRpy(x, y, heightMm, kPi, 0.0, -kPi / 2);
}

Scene plateScene(double mountMm, Surface surface = Surface::Printed, double pitchRad = 0.0) {
    Scene s;
    s.name = "test";
    s.tableCenterMm = {0.0, 0.0};
    s.tableSizeMm = {3000.0, 3000.0};
    s.camera.falseMatchRate = 0.0;
    SceneObject plate;
    plate.name = "plate";
    plate.surface = surface;
    plate.sizeMm = {110.0, 110.0, 2.0};
    plate.mountHeightMm = mountMm;
    plate.pose = poseFromXyzRpy(0.0, 0.0, mountMm + 2.0, 0.0, pitchRad, 0.0);
    s.objects.push_back(plate);
    return s;
}

struct PlaneFit {
    Eigen::Vector3d normal;
    Eigen::Vector3d centroid;
    double rms = 0.0;
    int count = 0;
};

// Least-squares plane through the valid points (base frame) inside the plate's footprint.
PlaneFit fitPlate(const Frame& frame, const Pose& camera, const Pose& plate, double halfMm) {
    std::vector<Eigen::Vector3d> pts;
    for (int v = 0; v < frame.cloud.rows; ++v) {
        for (int u = 0; u < frame.cloud.cols; ++u) {
            const cv::Vec3f c = frame.cloud.at<cv::Vec3f>(v, u);
            if (c[2] == 0.0f) continue;
            const Eigen::Vector3d b = camera * Eigen::Vector3d(c[0], c[1], c[2]);
            const Eigen::Vector3d local = plate.inverse() * b;
            if (std::abs(local.x()) < halfMm && std::abs(local.y()) < halfMm) pts.push_back(b);
        }
    }
    PlaneFit fit;
    fit.count = static_cast<int>(pts.size());
    if (pts.size() < 3) return fit;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= static_cast<double>(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    fit.normal = es.eigenvectors().col(0);
    if (fit.normal.z() < 0) fit.normal = -fit.normal;
    fit.centroid = mean;
    double ss = 0.0;
    for (const auto& p : pts) ss += std::pow((p - mean).dot(fit.normal), 2);
    fit.rms = std::sqrt(ss / static_cast<double>(pts.size()));
    return fit;
}

double sigmaZ(const Scene& s, double z) {
    return z * z / (s.camera.focalPx * s.camera.baselineMm) * s.camera.disparityNoisePx;
}

}  // namespace

class StereoRendererTest : public QObject {
    Q_OBJECT
  private slots:
    void plateLiesOnItsPlaneWithinNoise() {
        const Scene s = plateScene(6.0);
        StereoRenderer r(s);
        const Pose cam = downLookingCamera(0.0, 0.0, 708.0);  // 700 mm above the plate
        Frame f;
        r.render(cam, {s.objects[0].pose}, 7, false, f);
        const PlaneFit fit = fitPlate(f, cam, s.objects[0].pose, 50.0);
        const double sz = sigmaZ(s, 700.0);  // about 0.44 mm
        qInfo("plate at 700 mm: %d points, plane rms %.3f mm (sigma_z %.3f mm), mean z %.3f",
              fit.count, fit.rms, sz, fit.centroid.z());
        // Most of the printed face is measured; a few low-contrast spots are holes.
        QVERIFY(fit.count > 0.6 * (100.0 * 100.0 / std::pow(700.0 / 1000.0, 2)));
        QVERIFY(fit.count < 0.995 * (100.0 * 100.0 / std::pow(700.0 / 1000.0, 2)));
        QVERIFY(fit.rms < 3.0 * sz);
        QVERIFY(fit.rms > 0.5 * sz);  // the noise is really there
        QVERIFY(std::abs(fit.centroid.z() - 8.0) < 0.2);
        QVERIFY(std::acos(fit.normal.z()) < 0.5 * kPi / 180.0);
    }

    void tiltedPlateNormalIsRecovered() {
        const double pitch = 20.0 * kPi / 180.0;
        const Scene s = plateScene(100.0, Surface::Printed, pitch);
        StereoRenderer r(s);
        const Pose cam = downLookingCamera(0.0, 0.0, 702.0);
        Frame f;
        r.render(cam, {s.objects[0].pose}, 3, false, f);
        const PlaneFit fit = fitPlate(f, cam, s.objects[0].pose, 50.0);
        const Eigen::Vector3d truth = s.objects[0].pose.linear().col(2);
        const double angle = std::acos(std::clamp(fit.normal.dot(truth), -1.0, 1.0));
        qInfo("tilted plate: normal error %.3f deg, rms %.3f mm", angle * 180.0 / kPi, fit.rms);
        QVERIFY(fit.count > 5000);
        QVERIFY(angle < 0.5 * kPi / 180.0);
        QVERIFY(fit.rms < 3.0 * sigmaZ(s, 600.0));
    }

    void noiseGrowsWithDepthSquared() {
        const Scene s = plateScene(0.0);
        StereoRenderer r(s);
        double rms[2];
        const double heights[2] = {502.0, 1002.0};
        for (int i = 0; i < 2; ++i) {
            const Pose cam = downLookingCamera(0.0, 0.0, heights[i]);
            Frame f;
            r.render(cam, {s.objects[0].pose}, 11, false, f);
            rms[i] = fitPlate(f, cam, s.objects[0].pose, 50.0).rms;
        }
        const double ratio = rms[1] / rms[0];
        qInfo("rms at 500 mm %.3f, at 1000 mm %.3f, ratio %.2f (z^2 gives 4)", rms[0], rms[1],
              ratio);
        QVERIFY(ratio > 3.2 && ratio < 4.8);
    }

    void untexturedTableAndPlainPlateGiveNoDepth() {
        const Scene printed = plateScene(6.0);
        StereoRenderer r(printed);
        const Pose cam = downLookingCamera(0.0, 0.0, 708.0);
        Frame f;
        r.render(cam, {printed.objects[0].pose}, 5, false, f);
        int outside = 0, outsideValid = 0, nonFinite = 0, notZero = 0;
        for (int v = 0; v < f.cloud.rows; ++v) {
            for (int u = 0; u < f.cloud.cols; ++u) {
                const cv::Vec3f c = f.cloud.at<cv::Vec3f>(v, u);
                if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
                    ++nonFinite;
                if (c[2] == 0.0f && (c[0] != 0.0f || c[1] != 0.0f)) ++notZero;
                // Pixels well outside the plate's image (the plate spans about +-79 px).
                if (std::abs(u - 319.5) > 90 || std::abs(v - 239.5) > 90) {
                    ++outside;
                    if (c[2] != 0.0f) ++outsideValid;
                }
            }
        }
        QCOMPARE(nonFinite, 0);
        QCOMPARE(notZero, 0);  // invalid is exactly (0,0,0)
        QVERIFY(outside > 200000);
        QCOMPARE(outsideValid, 0);

        const Scene plain = plateScene(6.0, Surface::Plain);
        StereoRenderer rp(plain);
        rp.render(cam, {plain.objects[0].pose}, 5, false, f);
        QCOMPARE(cv::countNonZero(f.cloud.reshape(1, f.cloud.rows * f.cloud.cols).col(2)), 0);
    }

    void depthEdgesLeaveAnOcclusionBand() {
        // A printed table, so the background has depth, and a plate 150 mm above it.
        Scene s = plateScene(150.0);
        s.tableSurface = Surface::Printed;
        s.tablePatternSeed = 9;
        StereoRenderer r(s);
        const Pose cam = downLookingCamera(0.0, 0.0, 852.0);  // plate at 700, table at 852
        Frame f;
        r.render(cam, {s.objects[0].pose}, 5, false, f);
        const double fb = 1000.0 * 90.0;
        const double jump = fb / 700.0 - fb / 852.0;  // about 22.9 px
        // Along the centre row: the plate spans u in about [241, 398] (55 mm at 700 mm).
        const int row = 240;
        const int plateLeft = static_cast<int>(std::ceil(319.5 - 55.0 * 1000.0 / 700.0));
        const int plateRight = static_cast<int>(std::floor(319.5 + 55.0 * 1000.0 / 700.0));
        auto valid = [&](int u) { return f.cloud.at<cv::Vec3f>(row, u)[2] != 0.0f; };
        auto countInvalidRun = [&](int start, int step) {
            int n = 0;
            for (int u = start; u >= 0 && u < f.cloud.cols && !valid(u); u += step) ++n;
            return n;
        };
        // Background just left of the plate is hidden from the right camera; count the run of
        // holes from the plate edge outwards, allowing the few texture holes of the table.
        int leftHoles = 0;
        for (int u = plateLeft - 1; u > plateLeft - 60; --u) leftHoles += valid(u) ? 0 : 1;
        const int rightRun = countInvalidRun(plateRight + 1, +1);
        qInfo("occlusion band: %d holes left of the plate (disparity jump %.1f px), %d right",
              leftHoles, jump, rightRun);
        QVERIFY(leftHoles >= jump - 1.0 && leftHoles <= jump + 10.0);
        QVERIFY(rightRun <= 6);
        // The plate's own edge pixels are holes too (the matching window straddles the jump).
        QVERIFY(!valid(plateLeft) || !valid(plateLeft + 1));
    }

    void falseMatchesLieFarBehind() {
        Scene s = plateScene(6.0);
        s.tableSurface = Surface::Printed;
        s.camera.falseMatchRate = 0.002;
        StereoRenderer r(s);
        const Pose cam = downLookingCamera(0.0, 0.0, 708.0);
        Frame f;
        r.render(cam, {s.objects[0].pose}, 21, false, f);
        int far = 0;
        for (int v = 0; v < f.cloud.rows; ++v) {
            for (int u = 0; u < f.cloud.cols; ++u) {
                if (f.cloud.at<cv::Vec3f>(v, u)[2] > 1.5 * 708.0) ++far;
            }
        }
        const double expected = 0.002 * 640 * 480;  // about 614
        qInfo("false matches: %d (expected about %.0f)", far, expected);
        QVERIFY(far > 0.4 * expected && far < 1.6 * expected);
    }

    void plateAppearsWhereItProjects() {
        Scene s = plateScene(6.0);
        s.objects[0].pose = poseFromXyzRpy(60.0, -40.0, 8.0, 0.0, 0.0, 0.4);
        StereoRenderer r(s);
        const Pose cam = downLookingCamera(0.0, 0.0, 708.0);
        Frame f;
        r.render(cam, {s.objects[0].pose}, 5, true, f);
        double su = 0, sv = 0;
        int n = 0;
        for (int v = 0; v < f.cloud.rows; ++v) {
            for (int u = 0; u < f.cloud.cols; ++u) {
                if (f.cloud.at<cv::Vec3f>(v, u)[2] == 0.0f) continue;
                su += u;
                sv += v;
                ++n;
            }
        }
        const Eigen::Vector3d c = cam.inverse() * s.objects[0].pose.translation();
        const double eu = 1000.0 * c.x() / c.z() + 319.5, ev = 1000.0 * c.y() / c.z() + 239.5;
        qInfo("centroid (%.2f, %.2f), projection (%.2f, %.2f)", su / n, sv / n, eu, ev);
        // Base +x is image up, base -y image right.
        QVERIFY(ev < 239.5 - 80.0 && eu > 319.5 + 50.0);
        QVERIFY(std::abs(su / n - eu) < 2.0);
        QVERIFY(std::abs(sv / n - ev) < 2.0);

        // In the right image the plate is shifted left by the disparity f*B/z.
        QCOMPARE(f.right.size(), f.left.size());
        auto plateColumn = [&](const cv::Mat& img) {
            const float tableGrey = static_cast<float>(img.at<std::uint8_t>(5, 5));
            double sum = 0;
            int count = 0;
            for (int v = 0; v < img.rows; ++v) {
                for (int u = 0; u < img.cols; ++u) {
                    if (std::abs(img.at<std::uint8_t>(v, u) - tableGrey) > 12.0f) {
                        sum += u;
                        ++count;
                    }
                }
            }
            return sum / count;
        };
        const double shift = plateColumn(f.left) - plateColumn(f.right);
        qInfo("left-right shift %.2f px, expected %.2f", shift, 90000.0 / c.z());
        QVERIFY(std::abs(shift - 90000.0 / c.z()) < 3.0);
    }

    // A disc covers a circle: its top face fills pi/4 of its bounding square in the true depth
    // (the corners a plate of the same size would fill show the table 20 mm below), its measured
    // points are centred where its pose projects, and castRay meets its top face inside the
    // circle only.
    void discCoversACircle() {
        Scene s = plateScene(20.0);
        s.objects[0].shape = ObjectShape::Disc;
        s.objects[0].sizeMm = {150.0, 150.0, 4.0};
        s.objects[0].pose = poseFromXyzRpy(0.0, 0.0, 24.0, 0.0, 0.0, 0.3);
        s.camera.disparityNoisePx = 0.0;
        StereoRenderer r(s);
        const Pose cam = downLookingCamera(0.0, 0.0, 624.0);
        Frame f;
        r.render(cam, {s.objects[0].pose}, 5, false, f);
        int top = 0;
        for (int v = 0; v < r.trueDepth().rows; ++v)
            for (int u = 0; u < r.trueDepth().cols; ++u)
                top += std::abs(r.trueDepth().at<float>(v, u) - 600.0f) < 0.5f;
        double su = 0, sv = 0;
        int n = 0;
        for (int v = 0; v < f.cloud.rows; ++v)
            for (int u = 0; u < f.cloud.cols; ++u) {
                if (f.cloud.at<cv::Vec3f>(v, u)[2] == 0.0f) continue;
                su += u;
                sv += v;
                ++n;
            }
        // 150 mm at 600 mm and f = 1000 px is 250 px across.
        const double squarePx = 250.0 * 250.0;
        qInfo("disc: top face %d px, %.4f of its bounding square (a circle: %.4f); %d measured",
              top, top / squarePx, kPi / 4, n);
        QVERIFY(std::abs(top / squarePx - kPi / 4) < 0.002);  // 0.7853 measured
        // The measured points: the rim eroded by the matching window, the centre unmoved.
        QVERIFY(n > 0.93 * top && n <= top);  // 0.947 of it measured
        QVERIFY(std::abs(su / n - 319.5) < 1.0);
        QVERIFY(std::abs(sv / n - 239.5) < 1.0);
        const auto rayTo = [&](double xMm, double yMm) {
            return r.castRay(cam, {s.objects[0].pose},
                             Eigen::Vector3d(xMm / 600.0, yMm / 600.0, 1.0));
        };
        const auto inside = rayTo(60.0, 0.0);
        QVERIFY(inside && std::abs(inside->depthMm - 600.0) < 1e-6);
        QVERIFY(inside->normalInCamera.z() < -0.999);
        // 68 mm along both image axes is 96 mm from the centre: past the 75 mm rim, inside the
        // square's corner; the ray goes on to the table.
        const auto corner = rayTo(68.0, 68.0);
        QVERIFY(corner && corner->depthMm > 620.0);
    }

    // The car's rays start at a coarse per-tile bound; an unbounded single-ray cast from the
    // camera must find the same surface on (nearly) every pixel, seen tilted and close.
    void carBoundLosesNoSurface() {
        const auto car = loadScene("contour-car");
        QVERIFY(car.ok());
        StereoRenderer r(car.value());
        const std::vector<Pose> poses{car->objects[0].pose};
        const Intrinsics& k = r.intrinsics();
        const Pose tiltedOverWindscreen = poseFromXyzRpy(640, 0, 330, kPi, 0.5, -kPi / 2);
        const Pose overBonnetFront = poseFromXyzRpy(730, 0, 365, kPi, 0.0, -kPi / 2);
        for (const Pose& cam :
             {car->robot.initialToolInBase, tiltedOverWindscreen, overBonnetFront}) {
            Frame f;
            r.render(cam, poses, 1, false, f);
            int compared = 0, disagree = 0, onCar = 0;
            for (int v = 0; v < k.height; v += 3) {
                for (int u = 0; u < k.width; u += 3) {
                    const Eigen::Vector3d dir((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
                    const auto hit = r.castRay(cam, poses, dir);
                    const double rendered = r.trueDepth().at<float>(v, u);
                    ++compared;
                    if (hit && hit->depthMm < 650.0) ++onCar;
                    if (!hit || std::abs(hit->depthMm - rendered) > 0.1) ++disagree;
                }
            }
            QVERIFY2(onCar > compared / 10, qPrintable(QString("only %1 car pixels").arg(onCar)));
            QVERIFY2(disagree <= compared / 2000,
                     qPrintable(QString("%1 of %2 pixels off the single-ray depth")
                                    .arg(disagree)
                                    .arg(compared)));
        }
    }

    // A still camera reuses the cast views: same true depth, fresh noise.
    void stillCameraReusesViewsWithFreshNoise() {
        const auto car = loadScene("contour-car");
        QVERIFY(car.ok());
        StereoRenderer r(car.value()), fresh(car.value());
        const std::vector<Pose> poses{car->objects[0].pose};
        const Pose cam = car->robot.initialToolInBase;
        Pose moved = cam;
        moved.translation().x() += 5.0;
        Frame a, b, c;
        r.render(cam, poses, 1, true, a);
        r.render(cam, poses, 2, true, b);
        QVERIFY(cv::norm(a.left, b.left, cv::NORM_L1) > 0.0);
        r.render(moved, poses, 3, true, b);
        fresh.render(moved, poses, 3, true, c);
        QCOMPARE(cv::norm(r.trueDepth(), fresh.trueDepth(), cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(b.left, c.left, cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(b.right, c.right, cv::NORM_INF), 0.0);
        r.render(cam, poses, 1, true, b);
        QCOMPARE(cv::norm(a.left, b.left, cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(a.cloud.reshape(1), b.cloud.reshape(1), cv::NORM_INF), 0.0);
    }

    void renderTime() {
        const auto scene = loadScene("paper-tracking");
        QVERIFY(scene.ok());
        StereoRenderer r(scene.value());
        std::vector<Pose> poses;
        for (const auto& o : scene->objects) poses.push_back(o.pose);
        const Pose cam = scene->robot.initialToolInBase;
        for (bool right : {false, true}) {
            Frame f;
            r.render(cam, poses, 1, right, f);  // warm up
            const int n = 30;
            const auto t0 = std::chrono::steady_clock::now();
            for (int i = 0; i < n; ++i)
                r.render(cam, poses, static_cast<std::uint64_t>(i), right, f);
            const double ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                    .count() /
                n;
            qInfo("paper-tracking render, right image %s: %.2f ms per frame", right ? "on" : "off",
                  ms);
        }
        const auto car = loadScene("contour-car");
        QVERIFY(car.ok());
        StereoRenderer rc(car.value());
        Frame f;
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < 10; ++i)
            rc.render(car->robot.initialToolInBase, {car->objects[0].pose}, 1, false, f);
        qInfo("contour-car render, right image off: %.2f ms per frame",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                      .count() /
                  10);
        QVERIFY(cv::countNonZero(f.cloud.reshape(1, f.cloud.rows * f.cloud.cols).col(2)) > 100000);
    }
};

QTEST_GUILESS_MAIN(StereoRendererTest)
#include "test_sim_stereo_renderer.moc"
