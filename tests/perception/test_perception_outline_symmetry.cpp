// The yaw by the outline's symmetry: a square's sides from its outline (SquareOutline) at any
// yaw and partly hidden, a disc told apart from a square, and the tracker's yaw modulo 90 degrees
// for a square, modulo 180 for a rectangle (as before), none for a disc.

#include "core/perception/BlobAnalyzer.h"
#include "core/perception/CloudPreprocessor.h"
#include "core/perception/SquareOutline.h"
#include "core/perception/TargetTracker.h"

#include <QtTest>

#include "tests/perception/SyntheticScene.h"

#include <cmath>
#include <optional>

using namespace vgr;
using namespace vgr::test;

namespace {
constexpr double kDeg = CV_PI / 180.0;
constexpr double kDt = 1.0 / 30.0;

Plate squareAt(double x, double y, double z, double yawDeg, double sideMm = 100.0) {
    Plate p;
    p.centreMm = {x, y, z};
    p.yawRad = yawDeg * kDeg;
    p.lengthMm = p.widthMm = sideMm;
    return p;
}

Plate discAt(double x, double y, double z, double diameterMm = 100.0) {
    Plate p = squareAt(x, y, z, 0.0, diameterMm);
    p.disc = true;
    return p;
}

// How far apart two directions are when a quarter turn leaves them alike (degrees, 0..45).
double quarterTurnErrorDeg(double a, double b) {
    return std::abs(std::remainder(a - b, CV_PI / 2)) / kDeg;
}

double halfTurnErrorDeg(double a, double b) {
    return std::abs(std::remainder(a - b, CV_PI)) / kDeg;
}

cv::Point2i clickOn(const SyntheticScene& s, int plate) {
    return cv::Point2i(project(s.camera, s.plates[plate].centreMm));
}

QString describe(const TargetObservation& o) {
    return QString("%1: %2").arg(toString(o.status)).arg(QString::fromStdString(o.reason));
}

// The outline of the blob under plate 0's centre, in the band around its depth.
std::optional<SquareOutlineMeasurement> measureOutline(const SyntheticScene& s) {
    const RenderedScene r = render(s);
    cv::Mat mask;
    bandPassMask(r.frame.cloud, 2000.0, s.plates[0].centreMm.z(), 30.0, mask);
    BlobAnalyzer analyzer;
    std::vector<Blob> blobs;
    analyzer.analyze(mask, BlobSettings{}, blobs);
    const cv::Point2i centre = clickOn(s, 0);
    const int label = analyzer.labels().at<int>(centre);
    for (const Blob& b : blobs)
        if (b.label == label && label > 0) return SquareOutline{}.measure(analyzer.labels(), b);
    return std::nullopt;
}
}  // namespace

class OutlineSymmetryTest : public QObject {
    Q_OBJECT

  private slots:
    void squareSidesAtAnyYaw_data() {
        QTest::addColumn<double>("yawDeg");
        QTest::addColumn<double>("sideMm");
        QTest::addColumn<double>("depthMm");
        for (const double yaw : {0.0, 7.0, 22.5, 30.0, 44.0, -37.0, 60.0, 89.0})
            QTest::addRow("yaw %g, 100 mm at 600", yaw) << yaw << 100.0 << 600.0;
        // 45 pixels a side: the smallest target of the campaign at its farthest.
        QTest::addRow("yaw 17, 60 mm at 1300") << 17.0 << 60.0 << 1300.0;
    }
    void squareSidesAtAnyYaw() {
        QFETCH(double, yawDeg);
        QFETCH(double, sideMm);
        QFETCH(double, depthMm);
        SyntheticScene s;
        s.tableDepthMm = depthMm + 300.0;
        s.plates = {squareAt(20.0, -15.0, depthMm, yawDeg, sideMm)};
        const auto m = measureOutline(s);
        QVERIFY(m.has_value());
        const double error = quarterTurnErrorDeg(m->sideDirectionRad, yawDeg * kDeg);
        qInfo("yaw %.1f: side error %.3f deg, rectangle fill %.3f", yawDeg, error,
              m->rectangleFill);
        QVERIFY2(error < 0.3, qPrintable(QString::number(error)));
        QVERIFY(m->sideDirectionRad > -CV_PI / 4 - 1e-9 && m->sideDirectionRad <= CV_PI / 4);
        QVERIFY2(m->rectangleFill > 0.93, qPrintable(QString::number(m->rectangleFill)));
    }

    // A nearer plate (outside the band) cuts a corner off the square along a straight edge, at
    // an angle to its sides: the cut only takes area away inside the minimum-area rectangle.
    void partlyHiddenSquareKeepsItsSides_data() {
        QTest::addColumn<double>("cutDeg");   // the occluder's edge against the square's sides
        QTest::addColumn<double>("reachMm");  // how far in from the corner, along the diagonal
        for (const double cut : {10.0, 22.5, 35.0, 45.0})
            for (const double reach : {10.0, 25.0, 50.0})
                QTest::addRow("cut at %g deg, %g mm in", cut, reach) << cut << reach;
    }
    void partlyHiddenSquareKeepsItsSides() {
        QFETCH(double, cutDeg);
        QFETCH(double, reachMm);
        const double yawDeg = 12.0, yaw = yawDeg * kDeg;
        SyntheticScene s;
        s.plates = {squareAt(0.0, 0.0, 600.0, yawDeg)};
        // The occluder's edge runs at 90 + cut degrees to the square's x side through the point
        // reachMm in from the corner at (+50, +50) along the diagonal (45 degrees: across it);
        // the occluder lies beyond it, at 480 mm, scaled to hide the same part from the camera.
        const double edge = yaw + (90.0 + cutDeg) * kDeg;
        const Eigen::Vector2d corner = Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(50.0, 50.0);
        const Eigen::Vector2d onEdge = corner - corner.normalized() * reachMm;
        Eigen::Vector2d away(-std::sin(edge), std::cos(edge));
        if (away.dot(corner) < 0.0) away = -away;
        constexpr double kOccluderMm = 400.0, kScale = 480.0 / 600.0;
        Plate occluder;
        occluder.yawRad = edge;
        const Eigen::Vector2d centre = (onEdge + away * kOccluderMm / 2) * kScale;
        occluder.centreMm = {centre.x(), centre.y(), 480.0};
        occluder.lengthMm = occluder.widthMm = kOccluderMm * kScale;
        s.plates.push_back(occluder);
        const auto m = measureOutline(s);
        QVERIFY(m.has_value());
        const double error = quarterTurnErrorDeg(m->sideDirectionRad, yaw);
        qInfo("cut at %.1f deg, %.0f mm in: side error %.3f deg, rectangle fill %.3f", cutDeg,
              reachMm, error, m->rectangleFill);
        QVERIFY2(error < 0.3, qPrintable(QString::number(error)));
    }

    void discHasNoSides_data() {
        QTest::addColumn<double>("diameterMm");
        QTest::addColumn<double>("depthMm");
        QTest::addColumn<double>("noiseMm");
        QTest::newRow("100 mm at 600") << 100.0 << 600.0 << 0.0;
        QTest::newRow("100 mm at 600, noisy depth") << 100.0 << 600.0 << 2.0;
        QTest::newRow("200 mm at 500") << 200.0 << 500.0 << 0.0;
        QTest::newRow("60 mm at 1300") << 60.0 << 1300.0 << 0.0;
    }
    void discHasNoSides() {
        QFETCH(double, diameterMm);
        QFETCH(double, depthMm);
        QFETCH(double, noiseMm);
        SyntheticScene s;
        s.tableDepthMm = depthMm + 300.0;
        s.depthNoiseMm = noiseMm;
        s.plates = {discAt(10.0, 5.0, depthMm, diameterMm)};
        const auto m = measureOutline(s);
        QVERIFY(m.has_value());
        qInfo("disc %.0f mm at %.0f mm: rectangle fill %.3f", diameterMm, depthMm,
              m->rectangleFill);
        QVERIFY2(m->rectangleFill < 0.8, qPrintable(QString::number(m->rectangleFill)));
    }

    // The tracker: a square's yaw is measured modulo 90 degrees, trusted, and the nearest of its
    // quarter turns to the camera's yaw, so the yaw loop turns at most 45 degrees.
    void squareYawIsTrustedModuloAQuarterTurn_data() {
        QTest::addColumn<double>("yawDeg");
        for (const double yaw : {0.0, 30.0, -40.0, 80.0, 135.0})
            QTest::addRow("yaw %g", yaw) << yaw;
    }
    void squareYawIsTrustedModuloAQuarterTurn() {
        QFETCH(double, yawDeg);
        SyntheticScene s;
        s.plates = {squareAt(30.0, -20.0, 600.0, yawDeg)};
        TargetTracker tracker;
        const TargetObservation o = tracker.select(render(s).frame, clickOn(s, 0));
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        QVERIFY(o.quality.isTrusted(PoseAxis::Yaw));
        QCOMPARE(o.quality.outline, OutlineSymmetry::QuarterTurn);
        QVERIFY2(quarterTurnErrorDeg(o.yawRad, yawDeg * kDeg) < 0.3,
                 qPrintable(QString::number(o.yawRad / kDeg)));
        QVERIFY(std::abs(o.yawRad) <= CV_PI / 4 + 1e-9);
    }

    // A square turning at 90 deg/s: the yaw follows it continuously through every quarter turn
    // (no jump of 90 degrees where the sides pass 45 degrees).
    void turningSquareYawIsContinuous() {
        SyntheticScene s;
        s.plates = {squareAt(0.0, 0.0, 600.0, 10.0)};
        TargetTracker tracker;
        TargetObservation o = tracker.select(render(s).frame, clickOn(s, 0));
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        double turnedDeg = 0.0, worstDeg = 0.0;
        double last = o.yawRad;
        for (int i = 1; i <= 60; ++i) {
            s.plates[0].yawRad += 3.0 * kDeg;
            o = tracker.update(render(s, i + 1, i * kDt).frame);
            QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
            QVERIFY(o.quality.isTrusted(PoseAxis::Yaw));
            const double step = wrapAngle(o.yawRad - last) / kDeg;
            QVERIFY2(std::abs(step - 3.0) < 0.5,
                     qPrintable(QString("frame %1: the yaw stepped %2 deg").arg(i).arg(step)));
            turnedDeg += step;
            last = o.yawRad;
            worstDeg = std::max(worstDeg, quarterTurnErrorDeg(o.yawRad, s.plates[0].yawRad));
        }
        qInfo("turned %.2f deg of 180, worst error %.3f deg", turnedDeg, worstDeg);
        QVERIFY(std::abs(turnedDeg - 180.0) < 1.0);
        QVERIFY(worstDeg < 0.3);
    }

    void discYawIsNeverTrustedAndSaysSo() {
        SyntheticScene s;
        s.plates = {discAt(0.0, 0.0, 600.0)};
        TargetTracker tracker;
        TargetObservation o = tracker.select(render(s).frame, clickOn(s, 0));
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        for (int i = 1; i <= 10; ++i) {
            QVERIFY(!o.quality.isTrusted(PoseAxis::Yaw));
            QVERIFY(o.quality.isTrusted(PoseAxis::X) && o.quality.isTrusted(PoseAxis::Pitch));
            QCOMPARE(o.quality.outline, OutlineSymmetry::Round);
            QVERIFY2(o.reason.find("round outline: no yaw") != std::string::npos,
                     qPrintable(describe(o)));
            s.plates[0].centreMm.x() += 2.0;
            o = tracker.update(render(s, i + 1, i * kDt).frame);
            QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        }
    }

    // A rectangle keeps its major axis, modulo 180 degrees: yaw 80 stays 80, not -10.
    void rectangleYawIsItsMajorAxis() {
        SyntheticScene s;
        Plate p = squareAt(0.0, 0.0, 600.0, 80.0);
        p.lengthMm = 110.0;
        p.widthMm = 70.0;
        s.plates = {p};
        TargetTracker tracker;
        const TargetObservation o = tracker.select(render(s).frame, clickOn(s, 0));
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        QVERIFY(o.quality.isTrusted(PoseAxis::Yaw));
        QCOMPARE(o.quality.outline, OutlineSymmetry::HalfTurn);
        QVERIFY2(halfTurnErrorDeg(o.yawRad, 80.0 * kDeg) < 0.5,
                 qPrintable(QString::number(o.yawRad / kDeg)));
    }

    // A square partly hidden by an identical one sliding over it: the yaw is taken from whole
    // views, or from the true edges of the visible part, or held; never the visible part's axis.
    void partlyHiddenSquareKeepsItsYaw() {
        SyntheticScene s;
        s.plates = {squareAt(0.0, 0.0, 600.0, 25.0), squareAt(-200.0, 0.0, 480.0, 25.0)};
        TargetTracker tracker;
        TargetObservation o = tracker.select(render(s).frame, clickOn(s, 0));
        QVERIFY2(o.status == TargetStatus::Locked, qPrintable(describe(o)));
        int trustedWhilePartial = 0;
        bool sawPartial = false;
        for (int i = 1; i <= 30; ++i) {
            const double t = i * kDt;
            s.plates[1].centreMm.x() = -200.0 + 140.0 * std::min(t / 0.6, 1.0);
            o = tracker.update(render(s, i + 1, t).frame);
            QVERIFY2(o.status == TargetStatus::Locked,
                     qPrintable(QString("frame %1 ").arg(i) + describe(o)));
            QCOMPARE(o.quality.outline, OutlineSymmetry::QuarterTurn);
            const double error = quarterTurnErrorDeg(o.yawRad, 25.0 * kDeg);
            QVERIFY2(error < 1.0, qPrintable(QString("frame %1: yaw error %2 deg, visible %3")
                                                 .arg(i)
                                                 .arg(error)
                                                 .arg(o.quality.visibleAreaRatio)));
            if (o.quality.visibleAreaRatio < 0.9) {
                sawPartial = true;
                if (o.quality.isTrusted(PoseAxis::Yaw)) ++trustedWhilePartial;
            }
        }
        QVERIFY(sawPartial);
        qInfo("partly hidden frames with a measured yaw (true edges): %d", trustedWhilePartial);
    }
};

QTEST_GUILESS_MAIN(OutlineSymmetryTest)
#include "test_perception_outline_symmetry.moc"
