// The tracker on synthetic organized clouds with known truth: selection, measurement accuracy,
// identical neighbours, holes, occlusion and re-acquisition, ambiguity, camera motion, bad input.

#include "core/perception/TargetTracker.h"

#include <QtTest>

#include "tests/perception/SyntheticScene.h"
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>

using namespace vgr;
using namespace vgr::test;

namespace {
constexpr double kDeg = CV_PI / 180.0;
constexpr double kDt = 1.0 / 30.0;

Plate plateAt(double x, double y, double z, double yawDeg = 0.0) {
    Plate p;
    p.centreMm = {x, y, z};
    p.yawRad = yawDeg * kDeg;
    p.lengthMm = 110.0;
    p.widthMm = 70.0;
    return p;
}

cv::Point2i clickOn(const SyntheticScene& s, int plate) {
    return cv::Point2i(project(s.camera, s.plates[plate].centreMm));
}

double axisErrorDeg(double a, double b) {
    double d = std::fmod(std::abs(a - b), CV_PI);
    return std::min(d, CV_PI - d) / kDeg;
}

double xyError(const TargetObservation& o, const Plate& p) {
    return (o.pose.translation() - p.centreMm).head<2>().norm();
}

QString describe(const TargetObservation& o) {
    return QString("%1: %2").arg(toString(o.status)).arg(QString::fromStdString(o.reason));
}

bool allFinite(const TargetObservation& o) {
    return isFinite(o.pose) && o.velocityMmS.allFinite() && std::isfinite(o.rollRad) &&
           std::isfinite(o.pitchRad) && std::isfinite(o.yawRad) && std::isfinite(o.centroidPx.x) &&
           std::isfinite(o.centroidPx.y);
}
}  // namespace

class TargetTrackerTest : public QObject {
    Q_OBJECT

  private slots:
    void selectionMeasuresAFacingPlate_data() {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("yawDeg");
        QTest::newRow("centre") << 0.0 << 0.0 << 0.0;
        QTest::newRow("left, yaw 20") << -120.0 << 30.0 << 20.0;
        QTest::newRow("right, yaw -45") << 110.0 << -60.0 << -45.0;
        QTest::newRow("yaw 80") << 30.0 << 20.0 << 80.0;
    }
    void selectionMeasuresAFacingPlate() {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, yawDeg);
        SyntheticScene s;
        s.plates = {plateAt(x, y, 600.0, yawDeg)};
        const RenderedScene r = render(s);
        TargetTracker tracker;
        const TargetObservation o = tracker.select(r.frame, clickOn(s, 0) + cv::Point2i(7, -4));
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        const cv::Point2d truthPx = project(s.camera, s.plates[0].centreMm);
        QVERIFY2(cv::norm(o.centroidPx - truthPx) < 1.0,
                 qPrintable(QString::number(cv::norm(o.centroidPx - truthPx))));
        QVERIFY2((o.pose.translation() - s.plates[0].centreMm).norm() < 1.0,
                 qPrintable(QString::number((o.pose.translation() - s.plates[0].centreMm).norm())));
        QVERIFY2(axisErrorDeg(o.yawRad, yawDeg * kDeg) < 1.0,
                 qPrintable(QString::number(o.yawRad / kDeg)));
        QVERIFY(std::abs(o.pitchRad) < 0.5 * kDeg && std::abs(o.rollRad) < 0.5 * kDeg);
        QVERIFY(o.quality.trusted == (std::array<bool, 6>{true, true, true, true, true, true}));
        QCOMPARE(o.quality.identityConfidence, 1.0);
        QVERIFY(o.quality.planeResidualMm < 0.1);
        // The pose's z axis is the normal toward the camera, its x axis the major axis.
        QVERIFY(o.pose.linear().col(2).z() < -0.999);
        QVERIFY(axisErrorDeg(std::atan2(o.pose.linear()(1, 0), o.pose.linear()(0, 0)),
                             yawDeg * kDeg) < 1.0);
        QVERIFY(!o.explanation.bandPassMask.empty());
        QCOMPARE(o.explanation.candidates.size(), std::size_t(1));
        QVERIFY(o.explanation.candidates[0].chosen);
    }

    void tiltedPlateBothOrientationMethods_data() {
        QTest::addColumn<double>("pitchDeg");
        QTest::addColumn<double>("rollDeg");
        QTest::addColumn<int>("method");
        for (int m = 0; m < 2; ++m) {
            const char* name = m == 0 ? "plane" : "windows";
            QTest::newRow(qPrintable(QString("%1 pitch 30").arg(name))) << 30.0 << 0.0 << m;
            QTest::newRow(qPrintable(QString("%1 roll -30").arg(name))) << 0.0 << -30.0 << m;
            QTest::newRow(qPrintable(QString("%1 20/15").arg(name))) << 20.0 << 15.0 << m;
        }
    }
    void tiltedPlateBothOrientationMethods() {
        QFETCH(double, pitchDeg);
        QFETCH(double, rollDeg);
        QFETCH(int, method);
        SyntheticScene s;
        Plate p = plateAt(20.0, -10.0, 600.0, 10.0);
        p.pitchRad = pitchDeg * kDeg;
        p.rollRad = rollDeg * kDeg;
        s.plates = {p};
        const RenderedScene r = render(s);
        PerceptionConfig config;
        config.orientation =
            method == 0 ? OrientationMethod::PlaneFit : OrientationMethod::PaperWindows;
        TargetTracker tracker(config);
        const TargetObservation o = tracker.select(r.frame, clickOn(s, 0));
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        QVERIFY2(std::abs(o.pitchRad / kDeg - pitchDeg) < 0.5,
                 qPrintable(QString::number(o.pitchRad / kDeg)));
        QVERIFY2(std::abs(o.rollRad / kDeg - rollDeg) < 0.5,
                 qPrintable(QString::number(o.rollRad / kDeg)));
        // Centroid against the rendered region's, position against the plate under that pixel.
        const cv::Point2d truthPx = visibleCentroid(r, 0);
        QVERIFY(cv::norm(o.centroidPx - truthPx) < 1.0);
        const Eigen::Vector3d truth = rayOnPlate(s.camera, p, truthPx);
        QVERIFY2((o.pose.translation() - truth).norm() < 1.0,
                 qPrintable(QString::number((o.pose.translation() - truth).norm())));
        QVERIFY(o.pose.linear().col(2).dot(plateRotation(p).col(2)) > std::cos(0.5 * kDeg));
    }

    void holesInsideTheTargetAreFilled() {
        SyntheticScene s;
        s.plates = {plateAt(0.0, 0.0, 600.0, 15.0)};
        const cv::Point2i c = clickOn(s, 0);
        s.holes = {{c, 4},
                   {c + cv::Point2i(40, 10), 5},
                   {c + cv::Point2i(-50, -20), 3},
                   {c + cv::Point2i(10, 35), 4}};
        const RenderedScene r = render(s);
        TargetTracker tracker;
        const TargetObservation o = tracker.select(r.frame, c);
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        QVERIFY(cv::norm(o.centroidPx - project(s.camera, s.plates[0].centreMm)) < 1.0);
        QVERIFY((o.pose.translation() - s.plates[0].centreMm).norm() < 1.0);
        QVERIFY(o.quality.windowGrowthPx > 0);  // the centre window had to grow out of the hole
        QVERIFY(o.quality.validPoints < o.explanation.candidates[0].areaPx);
    }

    void identicalNeighboursSideBySide() {
        SyntheticScene s;
        s.plates = {plateAt(-70.0, 0.0, 600.0), plateAt(70.0, 0.0, 600.0)};  // 30 mm gap
        TargetTracker tracker;
        TargetObservation o = tracker.select(render(s).frame, clickOn(s, 1));
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        QCOMPARE(o.explanation.candidates.size(), std::size_t(2));
        // The target moves toward its neighbour and back at 90 mm/s; the neighbour stays.
        for (int i = 1; i <= 45; ++i) {
            const double t = i * kDt;
            s.plates[1].centreMm.y() = 90.0 * (t < 0.75 ? t : 1.5 - t);
            s.plates[1].centreMm.x() = 70.0 + 20.0 * std::sin(t * 4.0);
            o = tracker.update(render(s, i + 1, t).frame);
            QVERIFY2(o.status == TargetStatus::Locked,
                     qPrintable(QString("frame %1 ").arg(i) + describe(o)));
            QVERIFY2(xyError(o, s.plates[1]) < 1.0,
                     qPrintable(QString::number(xyError(o, s.plates[1]))));
            QVERIFY(o.quality.identityConfidence > 0.8);
            int chosen = 0;
            for (const auto& c : o.explanation.candidates) chosen += c.chosen ? 1 : 0;
            QCOMPARE(chosen, 1);
        }
        QVERIFY(std::abs(o.velocityMmS.y()) < 150.0);
    }

    // The paper's Figure 11: an identical object above the target covers part of it.
    void partlyHiddenUnderAnIdenticalObject() {
        SyntheticScene s;
        s.plates = {plateAt(0.0, 0.0, 600.0, 5.0), plateAt(-200.0, 0.0, 480.0, 5.0)};
        TargetTracker tracker;
        TargetObservation o = tracker.select(render(s).frame, clickOn(s, 0));
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        bool sawPartial = false;
        int fromEdges = 0;
        for (int i = 1; i <= 30; ++i) {
            const double t = i * kDt;
            s.plates[1].centreMm.x() = -200.0 + 150.0 * std::min(t / 0.6, 1.0);  // slides in, stops
            const RenderedScene r = render(s, i + 1, t);
            o = tracker.update(r.frame);
            QVERIFY2(o.status == TargetStatus::Locked,
                     qPrintable(QString("frame %1 ").arg(i) + describe(o)));
            QVERIFY(allFinite(o));
            QVERIFY(std::abs(o.pose.translation().z() - 600.0) < 1.0);
            if (o.quality.visibleAreaRatio < 0.8) {
                sawPartial = true;
                // The centroid is biased toward the visible part: x, y and yaw are either
                // flagged, or come from the true edges and are right; the plane is still good.
                const double xyErrorMm = o.pose.translation().head<2>().norm();
                QVERIFY2(!o.quality.isTrusted(PoseAxis::X) ||
                             (o.quality.positionFromEdges && xyErrorMm < 2.0),
                         qPrintable(QString("frame %1: x/y error %2 mm, ").arg(i).arg(xyErrorMm) +
                                    describe(o)));
                QVERIFY(o.quality.isTrusted(PoseAxis::Z));
                QVERIFY(o.quality.isTrusted(PoseAxis::Pitch) &&
                        o.quality.isTrusted(PoseAxis::Roll));
                QVERIFY(std::abs(o.pitchRad) < 0.5 * kDeg && std::abs(o.rollRad) < 0.5 * kDeg);
                // Held, or from the true edges: not the visible part's axis either way.
                QVERIFY2(axisErrorDeg(o.yawRad, 5.0 * kDeg) < 1.0,
                         qPrintable(QString("frame %1: yaw error %2 deg")
                                        .arg(i)
                                        .arg(axisErrorDeg(o.yawRad, 5.0 * kDeg))));
                if (o.quality.positionFromEdges) ++fromEdges;
            }
        }
        QVERIFY(sawPartial);
        QVERIFY(o.quality.visibleAreaRatio > 0.2 && o.quality.visibleAreaRatio < 0.7);
        qInfo("partly hidden frames located from their true edges: %d", fromEdges);
        QVERIFY(fromEdges > 0);
    }

    // A larger object slides over the target, hides it completely for about 0.6 s and moves on.
    // An identical neighbour 170 mm away must never take over.
    void occluderSlidingOverTheTarget() {
        SyntheticScene s;
        Plate occluder = plateAt(-330.0, 0.0, 480.0);
        occluder.lengthMm = 200.0;
        occluder.widthMm = 160.0;
        s.plates = {plateAt(0.0, 0.0, 600.0), plateAt(170.0, 0.0, 600.0), occluder};
        TargetTracker tracker;
        TargetObservation o = tracker.select(render(s).frame, clickOn(s, 0));
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        int occluded = 0, lockedAfter = 0;
        bool hidden = false;
        for (int i = 1; i <= 120; ++i) {
            const double t = i * kDt;
            s.plates[2].centreMm.x() = -330.0 + 160.0 * t;  // the occluder
            const RenderedScene r = render(s, i + 1, t);
            o = tracker.update(r.frame);
            QVERIFY(allFinite(o));
            QVERIFY2(o.status == TargetStatus::Locked || o.status == TargetStatus::Occluded,
                     qPrintable(QString("frame %1 ").arg(i) + describe(o)));
            QVERIFY2(xyError(o, s.plates[0]) < 60.0,
                     qPrintable(QString("frame %1: %2 mm ").arg(i).arg(xyError(o, s.plates[0])) +
                                describe(o)));
            if (o.status == TargetStatus::Occluded) {
                ++occluded;
                hidden = true;
                QVERIFY((o.quality.trusted == std::array<bool, 6>{}));
            }
            // Trusted x, y are measured; untrusted ones are the filter's, never the biased
            // centroid.
            if (o.status == TargetStatus::Locked)
                QVERIFY2(xyError(o, s.plates[0]) < (o.quality.isTrusted(PoseAxis::X) ? 3.0 : 8.0),
                         qPrintable(QString("frame %1: %2 mm, visible %3")
                                        .arg(i)
                                        .arg(xyError(o, s.plates[0]))
                                        .arg(o.quality.visibleAreaRatio)));
            if (hidden && o.status == TargetStatus::Locked) ++lockedAfter;
        }
        QVERIFY2(occluded >= 10, qPrintable(QString::number(occluded)));
        QVERIFY(lockedAfter >= 20);
        QVERIFY(o.quality.visibleAreaRatio > 0.95);
        QVERIFY(xyError(o, s.plates[0]) < 1.0);
    }

    void movingTargetReacquiredAfterHiding() {
        SyntheticScene s;
        Plate cover = plateAt(-10.0, 0.0, 450.0);
        cover.lengthMm = 90.0;
        cover.widthMm = 130.0;
        s.plates = {plateAt(-150.0, 0.0, 700.0), cover};
        TargetTracker tracker;
        TargetObservation o = tracker.select(render(s).frame, clickOn(s, 0));
        QVERIFY(o.status == TargetStatus::Locked);
        bool wasOccluded = false;
        for (int i = 1; i <= 81; ++i) {
            const double t = i * kDt;
            s.plates[0].centreMm.x() = -150.0 + 100.0 * t;  // 100 mm/s under the cover
            o = tracker.update(render(s, i + 1, t).frame);
            QVERIFY2(o.status != TargetStatus::Lost && o.status != TargetStatus::NoTarget,
                     qPrintable(QString("frame %1 ").arg(i) + describe(o)));
            if (o.status == TargetStatus::Occluded) {
                wasOccluded = true;
                QVERIFY2(xyError(o, s.plates[0]) < 40.0,
                         qPrintable(QString::number(xyError(o, s.plates[0]))));
            }
        }
        QVERIFY(wasOccluded);
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        QVERIFY(xyError(o, s.plates[0]) < 1.0);
        QVERIFY(std::abs(o.velocityMmS.x() - 100.0) < 15.0);
    }

    void hiddenLongerThanTheCoastTimeIsLost() {
        SyntheticScene s;
        Plate cover = plateAt(0.0, 0.0, 450.0);
        cover.lengthMm = 200.0;
        cover.widthMm = 200.0;
        s.plates = {plateAt(0.0, 0.0, 600.0)};
        TargetTracker tracker;
        QVERIFY(tracker.select(render(s).frame, clickOn(s, 0)).status == TargetStatus::Locked);
        s.plates.push_back(cover);
        TargetObservation o;
        const double coastS = PerceptionConfig{}.gates.maxCoastS;  // 1.5 s
        const int frames = static_cast<int>(std::ceil(coastS / kDt)) + 10;
        for (int i = 1; i <= frames; ++i) {
            o = tracker.update(render(s, i + 1, i * kDt).frame);
            QVERIFY(allFinite(o));
            if (i * kDt <= coastS) QCOMPARE(o.status, TargetStatus::Occluded);
        }
        QCOMPARE(o.status, TargetStatus::Lost);
        s.plates.pop_back();  // uncovered, but lost means lost: the operator selects again
        o = tracker.update(render(s, frames + 10, (frames + 10) * kDt).frame);
        QCOMPARE(o.status, TargetStatus::Lost);
        QVERIFY(!tracker.hasTarget());
    }

    void twoEqualCandidatesAreAmbiguous() {
        SyntheticScene s;
        s.plates = {plateAt(0.0, 0.0, 600.0)};
        // A gate wide enough to hold both of the objects below.
        PerceptionConfig config;
        config.gates.positionMm = 50.0;
        TargetTracker tracker(config);
        QVERIFY(tracker.select(render(s).frame, clickOn(s, 0)).status == TargetStatus::Locked);
        // The target is gone; two identical objects appear on either side of where it was, both
        // inside the position gate.
        s.plates = {plateAt(0.0, -45.0, 600.0), plateAt(0.0, 45.0, 600.0)};
        const TargetObservation o = tracker.update(render(s, 2, kDt).frame);
        QVERIFY2(o.status == TargetStatus::Ambiguous, qPrintable(describe(o)));
        QVERIFY(o.quality.identityConfidence < 0.6);
        QVERIFY(QString::fromStdString(o.reason).contains("nearly as well"));
        QVERIFY(allFinite(o));
    }

    void mergedWithANeighbourIsAmbiguous() {
        SyntheticScene s;
        s.plates = {plateAt(0.0, 0.0, 600.0), plateAt(200.0, 0.0, 600.0)};
        TargetTracker tracker;
        QVERIFY(tracker.select(render(s).frame, clickOn(s, 0)).status == TargetStatus::Locked);
        s.plates[1].centreMm.x() = 100.0;  // touching at the same height: one blob
        const TargetObservation o = tracker.update(render(s, 2, kDt).frame);
        QVERIFY2(o.status == TargetStatus::Ambiguous, qPrintable(describe(o)));
        QVERIFY(QString::fromStdString(o.reason).contains("merged"));
    }

    // The paper scene's case: the target on a 6 mm support touches, in the image, an identical
    // plate lying on the table. One band holds both; a band as narrow as the target splits them.
    void mergedWithANeighbourAtAnotherHeightIsSplit() {
        SyntheticScene s;
        s.plates = {plateAt(0.0, 0.0, 594.0), plateAt(200.0, 0.0, 600.0)};
        TargetTracker tracker;
        QVERIFY(tracker.select(render(s).frame, clickOn(s, 0)).status == TargetStatus::Locked);
        s.plates[1].centreMm.x() = 108.0;  // edge to edge in the image
        const TargetObservation o = tracker.update(render(s, 2, kDt).frame);
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        QVERIFY(QString::fromStdString(o.reason).contains("band narrowed"));
        QVERIFY(xyError(o, s.plates[0]) < 1.0);
        QVERIFY(o.explanation.bandHalfWidthMm < 5.0);
    }

    void clickBetweenTwoObjectsIsAmbiguous() {
        // No table: the click finds its height on both objects as its window grows.
        SyntheticScene s;
        s.tableDepthMm = 0.0;
        s.plates = {plateAt(-70.0, 0.0, 600.0), plateAt(70.0, 0.0, 600.0)};
        TargetTracker tracker;
        const TargetObservation o =
            tracker.select(render(s).frame, cv::Point2i(project(s.camera, {0.0, 0.0, 600.0})));
        QVERIFY2(o.status == TargetStatus::Ambiguous, qPrintable(describe(o)));
        QVERIFY(!tracker.hasTarget());
    }

    void cameraMotionKeepsTheVelocityOfAStaticTarget() {
        SyntheticScene s;
        s.plates = {plateAt(40.0, 0.0, 600.0)};
        TargetTracker withMotion, without;
        QVERIFY(withMotion.select(render(s).frame, clickOn(s, 0)).status == TargetStatus::Locked);
        QVERIFY(without.select(render(s).frame, clickOn(s, 0)).status == TargetStatus::Locked);
        // The camera moves +x at 120 mm/s: the static target moves -x in the camera frame.
        Pose step = Pose::Identity();
        step.translation().x() = 120.0 * kDt;
        TargetObservation a, b;
        for (int i = 1; i <= 25; ++i) {
            s.plates[0].centreMm.x() -= 120.0 * kDt;
            const RenderedScene r = render(s, i + 1, i * kDt);
            a = withMotion.update(r.frame, step);
            b = without.update(r.frame);
            QCOMPARE(a.status, TargetStatus::Locked);
            QCOMPARE(b.status, TargetStatus::Locked);
        }
        QVERIFY2(a.velocityMmS.norm() < 10.0, qPrintable(QString::number(a.velocityMmS.norm())));
        QVERIFY2(std::abs(b.velocityMmS.x() + 120.0) < 15.0,
                 qPrintable(QString::number(b.velocityMmS.x())));
        QVERIFY(xyError(a, s.plates[0]) < 1.0);
    }

    void badInputGivesAReasonNeverANaN() {
        SyntheticScene s;
        s.plates = {plateAt(0.0, 0.0, 600.0)};
        const RenderedScene good = render(s);
        TargetTracker tracker;
        auto expectNoTarget = [](const TargetObservation& o, const char* word) {
            QVERIFY2(o.status == TargetStatus::NoTarget, qPrintable(describe(o)));
            QVERIFY2(QString::fromStdString(o.reason).contains(word), qPrintable(describe(o)));
            QVERIFY(allFinite(o));
        };
        expectNoTarget(tracker.update(good.frame), "no target selected");
        Frame empty;
        expectNoTarget(tracker.select(empty, {10, 10}), "empty");
        Frame mismatched = good.frame;
        mismatched.left = cv::Mat(240, 320, CV_8UC1);
        expectNoTarget(tracker.select(mismatched, {10, 10}), "640x480");
        expectNoTarget(tracker.select(good.frame, {700, 10}), "outside");
        expectNoTarget(tracker.select(good.frame, {-1, 10}), "outside");
        Frame zeros = good.frame;
        zeros.cloud = cv::Mat(480, 640, CV_32FC3, cv::Scalar::all(0));
        expectNoTarget(tracker.select(zeros, {320, 240}), "no valid depth");
        Frame nans = good.frame;
        nans.cloud =
            cv::Mat(480, 640, CV_32FC3, cv::Scalar::all(std::numeric_limits<float>::quiet_NaN()));
        expectNoTarget(tracker.select(nans, {320, 240}), "no valid depth");
        // A click on the table, far from any depth in the band: the table itself is a blob, fine,
        // but a click where nothing is measured nearby is refused.
        Frame holed = good.frame;
        holed.cloud = good.frame.cloud.clone();
        cv::circle(holed.cloud, {40, 40}, 45, cv::Scalar::all(0), cv::FILLED);
        expectNoTarget(tracker.select(holed, {40, 40}), "no valid depth");

        // Garbage coordinates sprinkled over a good cloud: still locked and finite.
        Frame garbage;
        garbage.cloud = good.frame.cloud.clone();
        const float inf = std::numeric_limits<float>::infinity(),
                    nan = std::numeric_limits<float>::quiet_NaN();
        for (int i = 0; i < 4000; ++i) {
            const int u = (i * 7919) % 640, v = (i * 104729) % 480;
            garbage.cloud.at<cv::Vec3f>(v, u) = i % 3 == 0   ? cv::Vec3f(nan, 0, 600)
                                                : i % 3 == 1 ? cv::Vec3f(0, inf, 600)
                                                             : cv::Vec3f(0, 0, -inf);
        }
        TargetObservation o = tracker.select(garbage, clickOn(s, 0));
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        QVERIFY(allFinite(o));
        QVERIFY((o.pose.translation() - s.plates[0].centreMm).norm() < 1.0);
        // While tracking, a malformed frame is refused without losing the track.
        Frame wrongType;
        wrongType.cloud = cv::Mat(480, 640, CV_32FC1, cv::Scalar(1));
        expectNoTarget(tracker.update(wrongType), "CV_32FC3");
        QVERIFY(tracker.hasTarget());
        // An all-NaN cloud while tracking: the target is not seen, so it is predicted.
        nans.timestampS = 0.1;
        o = tracker.update(nans);
        QCOMPARE(o.status, TargetStatus::Occluded);
        QVERIFY(allFinite(o));
    }

    void measureAtPixelGivesHeightAndSlant() {
        SyntheticScene s;
        Plate p = plateAt(0.0, 0.0, 600.0);
        p.lengthMm = p.widthMm = 250.0;
        p.pitchRad = 12.0 * kDeg;
        p.rollRad = -8.0 * kDeg;
        s.plates = {p};
        const RenderedScene r = render(s);
        TargetTracker tracker;
        const cv::Point2i px(330, 250);
        const auto m = tracker.measureAtPixel(r.frame, px);
        QVERIFY2(m.ok(), m.ok() ? "" : m.error().c_str());
        QVERIFY((m->positionMm - rayOnPlate(s.camera, p, px)).norm() < 1.0);
        QVERIFY(std::abs(m->pitchRad / kDeg - 12.0) < 0.5);
        QVERIFY(std::abs(m->rollRad / kDeg + 8.0) < 0.5);
        QVERIFY(!tracker.measureAtPixel(r.frame, {640, 0}).ok());
    }
};

QTEST_GUILESS_MAIN(TargetTrackerTest)
#include "test_perception_target_tracker.moc"
