// Surface measurement (windows, plane fit) and the constant-velocity filter, against known truth.

#include "core/perception/SurfaceMeasurer.h"
#include "core/perception/SurfaceSampler.h"
#include "core/perception/TargetMotionFilter.h"

#include <QtTest>

#include "tests/perception/SyntheticScene.h"
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

using namespace vgr;
using namespace vgr::test;

namespace {
constexpr double kDeg = CV_PI / 180.0;

SyntheticScene tiltedPlate(double pitchDeg, double rollDeg, double noiseMm = 0.0) {
    SyntheticScene s;
    Plate p;
    p.centreMm = {10.0, -5.0, 600.0};
    p.pitchRad = pitchDeg * kDeg;
    p.rollRad = rollDeg * kDeg;
    p.lengthMm = 200.0;
    p.widthMm = 200.0;
    s.plates.push_back(p);
    s.depthNoiseMm = noiseMm;
    return s;
}

// Starts `f` on a target moving along `at` and shows it whole for `frames` frames at 30 frames/s,
// with 0.5 mm of noise on each axis; returns the index of the next frame.
int seenWhole(TargetMotionFilter& f, const std::function<Eigen::Vector3d(double)>& at,
              std::mt19937& rng, int frames) {
    std::normal_distribution<double> n(0.0, 0.5);
    f.initialize(at(0.0), 0.0);
    int i = 1;
    for (; i <= frames; ++i) {
        const double t = i / 30.0;
        f.predict(t);
        f.update(at(t) + Eigen::Vector3d(n(rng), n(rng), n(rng)));
    }
    return i;
}
}  // namespace

class SurfaceAndFilterTest : public QObject {
    Q_OBJECT

  private slots:
    void growingWindowFindsTheNearestDepth() {
        SyntheticScene s = tiltedPlate(0, 0);
        RenderedScene r = render(s);
        const cv::Point2i centre = cv::Point2i(project(s.camera, s.plates[0].centreMm));
        cv::circle(r.frame.cloud, centre, 6, cv::Scalar::all(0), cv::FILLED);
        const auto w =
            growingWindowAverage(r.frame.cloud, centre, 5, 25, SampleFilter{2000.0, nullptr});
        QVERIFY(w.ok());
        QVERIFY(w->halfSizePx > 2);  // had to grow
        QVERIFY(std::abs(w->meanMm.z() - 600.0) < 0.01);
        const auto none =
            growingWindowAverage(r.frame.cloud, centre, 5, 2, SampleFilter{2000.0, nullptr});
        QVERIFY(!none.ok());
        QVERIFY(QString::fromStdString(none.error()).contains("no valid depth"));
        QVERIFY(!growingWindowAverage(r.frame.cloud, {-1, 3}, 5, 2, SampleFilter{}).ok());
    }

    void planeFitAndWindowsRecoverTiltsUpTo30Degrees_data() {
        QTest::addColumn<double>("pitchDeg");
        QTest::addColumn<double>("rollDeg");
        QTest::newRow("flat") << 0.0 << 0.0;
        QTest::newRow("pitch 10") << 10.0 << 0.0;
        QTest::newRow("roll -20") << 0.0 << -20.0;
        QTest::newRow("pitch 30") << 30.0 << 0.0;
        QTest::newRow("roll 30") << 0.0 << 30.0;
        QTest::newRow("both 25/-25") << 25.0 << -25.0;
        QTest::newRow("both -30/30") << -30.0 << 30.0;
    }
    void planeFitAndWindowsRecoverTiltsUpTo30Degrees() {
        QFETCH(double, pitchDeg);
        QFETCH(double, rollDeg);
        const SyntheticScene s = tiltedPlate(pitchDeg, rollDeg);
        const RenderedScene r = render(s);
        const cv::Point2i centre = cv::Point2i(project(s.camera, s.plates[0].centreMm));
        PerceptionConfig config;
        SurfaceMeasurer measurer;
        for (auto method : {OrientationMethod::PlaneFit, OrientationMethod::PaperWindows}) {
            config.orientation = method;
            const auto m = measurer.atPixel(r.frame.cloud, centre, config, 40);
            QVERIFY2(m.ok(), m.ok() ? "" : m.error().c_str());
            QVERIFY(m->slantValid);
            QVERIFY2(
                std::abs(m->pitchRad / kDeg - pitchDeg) < 0.5,
                qPrintable(QString("%1: pitch %2").arg(toString(method)).arg(m->pitchRad / kDeg)));
            QVERIFY2(
                std::abs(m->rollRad / kDeg - rollDeg) < 0.5,
                qPrintable(QString("%1: roll %2").arg(toString(method)).arg(m->rollRad / kDeg)));
            // Position: the ray through the pixel on the plate, within 1 mm.
            const Eigen::Vector3d truth = rayOnPlate(s.camera, s.plates[0], cv::Point2d(centre));
            QVERIFY((m->positionMm - truth).norm() < 1.0);
        }
    }

    // With 1 mm depth noise and 5 % wild outliers the robust fit stays within 0.5 degrees.
    void planeFitRejectsOutliers() {
        SyntheticScene s = tiltedPlate(20.0, -12.0, 1.0);
        s.outlierRate = 0.05;
        const RenderedScene r = render(s);
        const cv::Point2i centre = cv::Point2i(project(s.camera, s.plates[0].centreMm));
        PlaneFitter fitter;
        const auto fit = fitter.fit(r.frame.cloud, cv::Rect(centre.x - 60, centre.y - 60, 121, 121),
                                    nullptr, 0, SampleFilter{2000.0, nullptr}, PlaneFitOptions{});
        QVERIFY2(fit.ok(), fit.ok() ? "" : fit.error().c_str());
        QVERIFY2(std::abs(fit->pitchRad / kDeg - 20.0) < 0.5,
                 qPrintable(QString::number(fit->pitchRad / kDeg)));
        QVERIFY2(std::abs(fit->rollRad / kDeg + 12.0) < 0.5,
                 qPrintable(QString::number(fit->rollRad / kDeg)));
        QVERIFY(fit->inliers < fit->points);         // the outliers were found
        QVERIFY(fit->inliers > 0.85 * fit->points);  // and only they
        QVERIFY(fit->residualMm > 0.5 && fit->residualMm < 2.0);
        QVERIFY(fit->normal.z() < 0.0);
    }

    void slantFailsClearlyWithoutDepth() {
        cv::Mat cloud(100, 100, CV_32FC3, cv::Scalar::all(0));
        const auto slant = windowSlant(cloud, {50, 50}, 5, SampleFilter{});
        QVERIFY(!slant.ok());
        PlaneFitter fitter;
        const auto fit = fitter.fit(cloud, cv::Rect(0, 0, 100, 100), nullptr, 0, SampleFilter{},
                                    PlaneFitOptions{});
        QVERIFY(!fit.ok());
        QVERIFY(QString::fromStdString(fit.error()).contains("valid points"));
    }

    void filterEstimatesConstantVelocity() {
        TargetMotionFilter f;
        f.configure(200.0, 0.3, 1.0, 300.0);
        const Eigen::Vector3d v(80.0, -40.0, 10.0);
        const Eigen::Vector3d p0(0.0, 0.0, 600.0);
        std::mt19937 rng(3);
        std::normal_distribution<double> n(0.0, 1.0);
        f.initialize(p0, 0.0);
        for (int i = 1; i <= 90; ++i) {
            const double t = i / 30.0;
            f.predict(t);
            QVERIFY(f.update(p0 + v * t + Eigen::Vector3d(n(rng), n(rng), n(rng))));
        }
        QVERIFY2((f.velocity() - v).norm() < 15.0,
                 qPrintable(QString::number((f.velocity() - v).norm())));
        // Coasting 0.5 s follows the motion: the tracker forgets the (noisy) acceleration of a
        // target it no longer sees.
        f.forgetAcceleration();
        QVERIFY(f.acceleration().isZero());
        const Eigen::Vector3d predicted = f.predict(3.5);
        qInfo("coasting 0.5 s: %.1f mm off", (predicted - (p0 + v * 3.5)).norm());
        QVERIFY((predicted - (p0 + v * 3.5)).norm() < 8.0);
        QVERIFY(!f.update(Eigen::Vector3d(NAN, 0, 0)));
        QVERIFY(f.position().allFinite());
    }

    // The paper's loop at 5x speed (radius 100 mm at 500 mm/s): the filter's prediction 70 ms
    // ahead (what the servo asks of it), p + v h + a h^2 / 2, stays nearer the circle than the
    // tangent p + v h. A slow turntable's 270 mm/s^2 is within the estimate's noise at 1 mm.
    void filterFollowsAFastTurn() {
        const double radius = 100.0, omega = 5.0;
        TargetMotionFilter f;
        f.configure(1500.0, 0.3, 1.0, 300.0);
        const auto at = [&](double t) {
            return Eigen::Vector3d(radius * std::cos(omega * t), radius * std::sin(omega * t),
                                   600.0);
        };
        std::mt19937 rng(5);
        std::normal_distribution<double> n(0.0, 1.0);
        f.initialize(at(0.0), 0.0);
        double tangentSum = 0.0, predictedSum = 0.0;
        for (int i = 1; i <= 150; ++i) {
            const double t = i / 30.0;
            f.predict(t);
            QVERIFY(f.update(at(t) + Eigen::Vector3d(n(rng), n(rng), n(rng))));
            if (i < 60) continue;  // settled
            const double h = 0.07;
            const Eigen::Vector3d tangent = f.position() + f.velocity() * h;
            const Eigen::Vector3d ahead = tangent + 0.5 * f.acceleration() * h * h;
            tangentSum += (tangent - at(t + h)).norm();
            predictedSum += (ahead - at(t + h)).norm();
        }
        qInfo(
            "500 mm/s turn, 70 ms ahead: mean error %.2f mm (tangent), %.2f mm (with acceleration)",
            tangentSum / 91.0, predictedSum / 91.0);
        QVERIFY(predictedSum < 0.85 * tangentSum);
    }

    // A fast target's acceleration changes faster: the curvature term raises the acceleration
    // noise with speed squared. On a path of straights joined by tight bends (radius 40 mm, the
    // paper loop's tightest is 37 mm) at 500 mm/s it predicts 70 ms ahead more closely than the
    // fixed level; a slow straight target's velocity is a little noisier with it. (With a
    // measurement noise near the configured 1.5 mm the balance turns: the term then costs more
    // than it gains.)
    void accelerationNoiseGrowsWithSpeed() {
        // A rounded square: four 150 mm straights, four quarter bends of radius 40 mm.
        const double side = 150.0, bend = 40.0, quarter = 0.5 * std::numbers::pi * bend;
        const auto roundedSquare = [&](double s) {
            s = std::fmod(s, 4.0 * (side + quarter));
            Eigen::Vector2d p(0.0, 0.0), dir(1.0, 0.0);
            for (int k = 0; k < 4; ++k) {
                const Eigen::Vector2d left(-dir.y(), dir.x());
                if (s <= side)
                    return Eigen::Vector3d(p.x() + dir.x() * s, p.y() + dir.y() * s, 600.0);
                p += dir * side;
                s -= side;
                const Eigen::Vector2d centre = p + left * bend;
                const double a = std::min(s, quarter) / bend;
                const Eigen::Vector2d q =
                    centre - left * bend * std::cos(a) + dir * bend * std::sin(a);
                if (s <= quarter) return Eigen::Vector3d(q.x(), q.y(), 600.0);
                p = centre + dir * bend;
                dir = left;
                s -= quarter;
            }
            return Eigen::Vector3d(p.x(), p.y(), 600.0);
        };
        const auto run = [&](double curvature, double speed, bool straight) {
            TargetMotionFilter::Settings settings;
            settings.curvatureSigmaPerMm = curvature;
            settings.initialVelocitySigmaMmS = 500.0;
            // The measurement noise as configured for the cell (1.5 mm); the cell's centroids
            // scatter by a few tenths of a millimetre (0.16 mm after the filter on a static plate).
            TargetMotionFilter f;
            f.configure(settings);
            const auto at = [&](double t) {
                return straight ? Eigen::Vector3d(speed * t, 0.0, 600.0) : roundedSquare(speed * t);
            };
            std::mt19937 rng(9);
            std::normal_distribution<double> n(0.0, 0.3);
            f.initialize(at(0.0), 0.0);
            double predictionError = 0.0, velocityJitter = 0.0;
            int counted = 0;
            Eigen::Vector3d lastVelocity = Eigen::Vector3d::Zero();
            for (int i = 1; i <= 240; ++i) {
                const double t = i / 30.0;
                f.predict(t);
                f.update(at(t) + Eigen::Vector3d(n(rng), n(rng), n(rng)));
                if (i > 60) {
                    const double h = 0.07;
                    const Eigen::Vector3d ahead =
                        f.position() + f.velocity() * h + 0.5 * f.acceleration() * h * h;
                    predictionError += (ahead - at(t + h)).squaredNorm();
                    velocityJitter += (f.velocity() - lastVelocity).norm();
                    ++counted;
                }
                lastVelocity = f.velocity();
            }
            return std::pair{std::sqrt(predictionError / counted), velocityJitter / counted};
        };
        const double fixedTurn = run(0.0, 500.0, false).first;
        const double scaledTurn = run(0.07, 500.0, false).first;
        const double fixedJitter = run(0.0, 100.0, true).second;
        const double scaledJitter = run(0.07, 100.0, true).second;
        qInfo(
            "500 mm/s through 40 mm bends, 70 ms ahead: RMS %.2f mm (fixed), %.2f mm (with speed); "
            "100 mm/s line: velocity change %.1f / %.1f mm/s per frame",
            fixedTurn, scaledTurn, fixedJitter, scaledJitter);
        QVERIFY(scaledTurn < 0.85 * fixedTurn);
        QVERIFY(scaledJitter < 1.4 * fixedJitter);
    }

    // A turntable plate (radius 110 mm, a turn in 4 s) slides under a cover: a few frames
    // measured with a growing bias (inflated noise), then 0.8 s unseen. Coasting along its arc
    // from the last clean view keeps the prediction near it; a straight coast leaves it far out.
    void steadyTurnCoastsAlongItsArc() {
        const double radius = 110.0, omega = 2.0 * std::numbers::pi / 4.0;
        // The unsteady target turns twice as fast from 1.7 s on.
        const auto angleAt = [&](double t, bool steady) {
            return omega * (t + (steady ? 0.0 : std::max(t - 1.7, 0.0)));
        };
        const auto at = [&](double t, bool steady = true) {
            return Eigen::Vector3d(radius * std::cos(angleAt(t, steady)),
                                   radius * std::sin(angleAt(t, steady)), 600.0);
        };
        const auto coast = [&](bool steady, double tolerance = 0.3) {
            TargetMotionFilter::Settings settings;
            settings.curvatureSigmaPerMm = 0.0;        // a fixed acceleration level
            settings.steadyTurnTolerance = tolerance;  // 0: never steady, always a straight coast
            TargetMotionFilter f;
            f.configure(settings);
            std::mt19937 rng(4);
            int i = seenWhole(  // 2.5 s
                f, [&](double t) { return at(t, steady); }, rng, 75);
            for (; i <= 84; ++i) {  // partly hidden: the centroid slides toward the visible part
                const double t = i / 30.0;
                f.predict(t);
                f.update(at(t, steady) + Eigen::Vector3d(2.0 * (i - 75), 0.0, 0.0),
                         Eigen::Vector3d(15.0, 15.0, 1.0));
            }
            double worst = 0.0;
            for (; i <= 108; ++i) {  // hidden for 0.8 s
                const double t = i / 30.0;
                f.forgetAcceleration();
                worst = std::max(worst, (f.predict(t) - at(t, steady)).norm());
            }
            return std::pair{worst, f.coastingOnArc()};
        };
        const auto [onArc, arcUsed] = coast(true);
        const auto [straight, straightArc] = coast(true, 0.0);
        const auto [unsteady, unsteadyArc] = coast(false);
        qInfo(
            "turntable hidden 0.8 s after 0.3 s partly hidden: worst prediction error %.1f mm "
            "along the arc, %.1f mm straight on",
            onArc, straight);
        QVERIFY(arcUsed && !straightArc);
        QVERIFY2(onArc < 25.0, qPrintable(QString::number(onArc)));
        QVERIFY(onArc < 0.3 * straight);
        QVERIFY2(!unsteadyArc, "a turn whose rate doubled is not coasted along an arc");
        Q_UNUSED(unsteady);
    }

    // A partly hidden target gives its height but not its centre: on the turntable, such a
    // height 4 mm off the turn's plane, with xy left free, must not tilt the coasting turn. A
    // velocity along the turn's axis would carry the prediction out of the height band the
    // target is searched in (70 mm/s of it lost the 60 s turntable run at 53.8 s).
    void heightOnlyViewKeepsTheTurnInItsPlane() {
        const double radius = 110.0, omega = 2.0 * std::numbers::pi / 4.0;
        const auto at = [&](double t) {
            return Eigen::Vector3d(radius * std::cos(omega * t), radius * std::sin(omega * t),
                                   600.0);
        };
        TargetMotionFilter::Settings settings;
        TargetMotionFilter f;
        f.configure(settings);
        std::mt19937 rng(7);
        int i = seenWhole(f, at, rng, 75);  // 2.5 s
        f.predict(i / 30.0);
        f.forgetAcceleration();  // hidden: coasts along the turn
        QVERIFY(f.coastingOnArc());
        // Three height-only views, 4 mm above the plane, then 1 s hidden.
        for (int k = 0; k < 3; ++k, ++i) {
            const double t = i / 30.0;
            f.predict(t);
            f.update(at(t) + Eigen::Vector3d(0.0, 0.0, 4.0), Eigen::Vector3d(1e5, 1e5, 1.5),
                     TargetMotionFilter::View::Partial);
        }
        QVERIFY(f.coastingOnArc());
        const double axial = std::abs(f.velocity().z());
        const double t1 = i / 30.0 + 1.0;
        const Eigen::Vector3d predicted = f.predict(t1);
        const double heightOff = std::abs(predicted.z() - at(t1).z());
        const double planeOff = (predicted - at(t1)).head<2>().norm();
        qInfo(
            "after height-only views and 1 s hidden: %.2f mm/s along the axis, %.1f mm off the "
            "plane, %.1f mm off in it",
            axial, heightOff, planeOff);
        QVERIFY(axial < 1.0);
        QVERIFY(heightOff < 5.0);  // the views' 4 mm at most, never growing with the coast
        QVERIFY(planeOff < 45.0);  // 36.6 mm: the arc from the last whole view, 1.1 s on
    }

    void filterFollowsTheCameraMotion() {
        TargetMotionFilter f;
        f.configure(200.0, 0.3, 1.0, 100.0);
        f.initialize(Eigen::Vector3d(0.0, 0.0, 600.0), 0.0);
        // The camera moves 50 mm toward the target and 20 mm along x, turning 10 degrees about z.
        Pose motion = Pose::Identity();
        motion.translation() = Eigen::Vector3d(20.0, 0.0, 50.0);
        motion.linear() =
            Eigen::AngleAxisd(10.0 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        f.applyCameraMotion(motion);
        const Eigen::Vector3d expected = motion.inverse() * Eigen::Vector3d(0.0, 0.0, 600.0);
        QVERIFY((f.position() - expected).norm() < 1e-9);
        QVERIFY(std::abs(f.position().z() - 550.0) < 1e-9);
    }
};

QTEST_GUILESS_MAIN(SurfaceAndFilterTest)
#include "test_perception_surface_and_filter.moc"
