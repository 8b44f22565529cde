// The centre and orientation of a partly hidden target from the true edges of what is left of it
// (PartialViewLocator), on synthetic clouds with a printed (textured) target over a plain table
// without depth: the paper's cell. Each way a side can be lost is tried: a nearer occluder,
// the stereo shadow (textured in the left image but without depth), and the image border.

#include "core/perception/BlobAnalyzer.h"
#include "core/perception/CloudPreprocessor.h"
#include "core/perception/OutlineWholeness.h"
#include "core/perception/PartialViewLocator.h"

#include <QtTest>

#include "tests/perception/SyntheticScene.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

using namespace vgr;
using namespace vgr::test;

// Not QCOMPARE on EdgeKind: QtTest would free the static text vgr::toString returns.

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kLengthMm = 120.0, kWidthMm = 100.0;

struct Prepared {
    RenderedScene rendered;
    cv::Mat mask;
    BlobAnalyzer analyzer;
    std::vector<Blob> blobs;
    int targetBlob = -1;
};

// A printed pattern of 8 px cells on plate 0 (and on every plate: they are identical), sensor
// noise everywhere, and no depth on the table: it is plain.
void printAndBlankTable(RenderedScene& r) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> grey(30, 225);
    std::normal_distribution<double> noise(0.0, 1.2);
    cv::Mat cells(r.frame.left.rows / 8 + 1, r.frame.left.cols / 8 + 1, CV_8UC1);
    for (int v = 0; v < cells.rows; ++v)
        for (int u = 0; u < cells.cols; ++u)
            cells.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(grey(rng));
    for (int v = 0; v < r.frame.left.rows; ++v)
        for (int u = 0; u < r.frame.left.cols; ++u) {
            const bool onPlate = r.plateIndex.at<int>(v, u) >= 0;
            const double g = onPlate ? cells.at<std::uint8_t>(v / 8, u / 8) : 128.0;
            r.frame.left.at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(g + noise(rng));
            if (!onPlate) r.frame.cloud.at<cv::Vec3f>(v, u) = cv::Vec3f(0, 0, 0);
        }
}

void prepare(Prepared& p, double bandCentreMm) {
    bandPassMask(p.rendered.frame.cloud, 2000.0, bandCentreMm, 30.0, p.mask);
    p.analyzer.analyze(p.mask, BlobSettings{150, 2000}, p.blobs);
    std::size_t best = 0;
    for (std::size_t i = 0; i < p.blobs.size(); ++i)
        if (p.blobs[i].areaPx > p.blobs[best].areaPx) best = i;
    p.targetBlob = p.blobs.empty() ? -1 : static_cast<int>(best);
}

// Plates rendered over a table without depth, printed, with `cut` applied to the cloud before
// the band-pass (a band the right camera cannot see), then the band and its blobs.
void renderPrinted(Prepared& p, const std::vector<Plate>& plates,
                   const std::function<void(cv::Mat&)>& cut = {}) {
    SyntheticScene s;
    s.tableDepthMm = 0.0;
    s.plates = plates;
    p.rendered = render(s);
    printAndBlankTable(p.rendered);
    if (cut) cut(p.rendered.frame.cloud);
    prepare(p, plates.front().centreMm.z());
}

PartialViewInput inputFor(const Prepared& p, const Plate& target, double givenYawRad) {
    PartialViewInput in;
    in.cloud = &p.rendered.frame.cloud;
    in.bandMask = &p.mask;
    in.labels = &p.analyzer.labels();
    in.left = &p.rendered.frame.left;
    in.blob = p.blobs[static_cast<std::size_t>(p.targetBlob)];
    in.bandCentreMm = target.centreMm.z();
    in.bandHalfWidthMm = 30.0;
    Plate given = target;
    given.yawRad = givenYawRad;
    in.axes = plateRotation(given);
    in.imageAxisRad = givenYawRad;
    in.sizeMm = Eigen::Vector2d(kLengthMm, kWidthMm);
    in.predictedMm = target.centreMm + Eigen::Vector3d(8.0, -6.0, 0.0);  // a drifted prediction
    return in;
}

Plate targetPlate(double yawDeg) {
    Plate t;
    t.centreMm = {0.0, 0.0, 600.0};
    t.yawRad = yawDeg * kDeg;
    t.lengthMm = kLengthMm;
    t.widthMm = kWidthMm;
    return t;
}

double axisErrorDeg(double a, double b) {
    const double d = std::remainder(a - b, std::numbers::pi);
    return std::abs(d) / kDeg;
}

}  // namespace

class PartialViewTest : public QObject {
    Q_OBJECT

  private slots:
    // A nearer twin covers the target's high-x side: that edge borders the occluder, the
    // others the plain table; the centre comes from the low edge and the known length.
    void nearerOccluderCutsOneSide() {
        const Plate target = targetPlate(0.0);
        Plate occluder = targetPlate(0.0);
        occluder.centreMm = {95.0, 0.0, 450.0};
        Prepared p;
        renderPrinted(p, {target, occluder});
        QVERIFY(p.targetBlob >= 0);
        PartialViewLocator locator;
        const auto est = locator.locate(inputFor(p, target, 0.0), PartialViewSettings{});
        QVERIFY2(est.ok(), est.ok() ? "" : est.error().c_str());
        qInfo("%s", est->summary.c_str());
        QVERIFY2(est->edges[0] == EdgeKind::True, toString(est->edges[0]));
        QVERIFY2(est->edges[1] == EdgeKind::Occluded, toString(est->edges[1]));
        QVERIFY(est->majorConstrained && est->minorConstrained);
        QVERIFY2((est->centreMm - target.centreMm).head<2>().norm() < 1.5,
                 qPrintable(QString("centre error %1 mm")
                                .arg((est->centreMm - target.centreMm).head<2>().norm())));
    }

    // The right camera cannot see a band of the target (the occluder's stereo shadow, the
    // image's left edge): no depth there, but the left image shows the print. That band is
    // the target going on, not background.
    void stereoShadowIsNotATrueEdge() {
        const Plate target = targetPlate(0.0);
        Prepared p;
        // No depth over the low-x 45 mm of the plate (x < -15 mm at z = 600: u < 295).
        renderPrinted(p, {target},
                      [](cv::Mat& cloud) { cloud.colRange(0, 295).setTo(cv::Scalar::all(0)); });
        PartialViewLocator locator;
        const auto est = locator.locate(inputFor(p, target, 0.0), PartialViewSettings{});
        QVERIFY2(est.ok(), est.ok() ? "" : est.error().c_str());
        qInfo("%s", est->summary.c_str());
        QVERIFY2(est->edges[0] == EdgeKind::Occluded, toString(est->edges[0]));
        QVERIFY2(est->edges[1] == EdgeKind::True, toString(est->edges[1]));
        QVERIFY((est->centreMm - target.centreMm).head<2>().norm() < 1.5);

        // Without the left image the same band reads as background: the cue is what decides.
        PartialViewInput blind = inputFor(p, target, 0.0);
        blind.left = nullptr;
        const auto guess = locator.locate(blind, PartialViewSettings{});
        QVERIFY(guess.ok());
        QVERIFY2(guess->edges[0] == EdgeKind::True, toString(guess->edges[0]));
    }

    // Cut at the image border: that side is not a true edge either.
    void imageBorderCutsOneSide() {
        Plate target = targetPlate(0.0);
        target.centreMm = {-170.0, 0.0, 600.0};  // its low-x edge lies 53 px outside the image
        Prepared p;
        renderPrinted(p, {target});
        PartialViewLocator locator;
        const auto est = locator.locate(inputFor(p, target, 0.0), PartialViewSettings{});
        QVERIFY2(est.ok(), est.ok() ? "" : est.error().c_str());
        qInfo("%s", est->summary.c_str());
        QVERIFY2(est->edges[0] == EdgeKind::ImageBorder, toString(est->edges[0]));
        QVERIFY2(est->edges[1] == EdgeKind::True, toString(est->edges[1]));
        QVERIFY((est->centreMm - target.centreMm).head<2>().norm() < 1.5);
    }

    // A diagonal cut turns the visible part's own axes by tens of degrees; the true edges keep
    // the target's orientation, even from a held yaw 30 degrees off.
    void orientationFromTrueEdgesUnderADiagonalCut() {
        const Plate target = targetPlate(-12.0);
        Plate occluder = targetPlate(40.0);
        occluder.centreMm = {85.0, -60.0, 450.0};
        Prepared p;
        renderPrinted(p, {target, occluder});
        PartialViewLocator locator;
        const auto est = locator.locate(inputFor(p, target, 18.0 * kDeg), PartialViewSettings{});
        QVERIFY2(est.ok(), est.ok() ? "" : est.error().c_str());
        qInfo("%s; image axis %.2f deg", est->summary.c_str(), est->imageAxisRad / kDeg);
        QVERIFY(est->axisFromEdges);
        QVERIFY2(
            axisErrorDeg(est->imageAxisRad, target.yawRad) < 1.0,
            qPrintable(
                QString("axis error %1 deg").arg(axisErrorDeg(est->imageAxisRad, target.yawRad))));
        if (est->majorConstrained && est->minorConstrained)
            QVERIFY((est->centreMm - target.centreMm).head<2>().norm() < 2.0);
    }

    // OutlineWholeness: an outline is whole when only background and twins at its height lie
    // beside it; a nearer occluder touching it, the stereo shadow's textured band without depth,
    // or the image border cut it. The ring is 10 mm at 600 mm with f = 1000 px: 17 px.
    void wholeOutlineAmongTwinsAndAClearOccluder() {
        const Plate target = targetPlate(0.0);
        Plate twin = targetPlate(0.0), occluder = targetPlate(0.0);
        twin.centreMm = {0.0, 105.0, 600.0};      // 5 mm beside it, at the target's height
        occluder.centreMm = {126.0, 0.0, 450.0};  // nearer, 46 px clear of it in the image
        Prepared p;
        renderPrinted(p, {target, twin, occluder});
        const auto around = surroundingsOf(inputFor(p, target, 0.0), PartialViewSettings{}, 17);
        qInfo("nearer %d, textured without depth %d", around.nearerPx, around.texturedNoDepthPx);
        QVERIFY(around.whole());
        QCOMPARE(around.nearerPx, 0);
    }

    void outlineCutByANearerOccluderIsNotWhole() {
        const Plate target = targetPlate(0.0);
        Plate occluder = targetPlate(0.0);
        occluder.centreMm = {103.0, 0.0, 450.0};  // covers the high-x 2 % of the target
        Prepared p;
        renderPrinted(p, {target, occluder});
        const auto around = surroundingsOf(inputFor(p, target, 0.0), PartialViewSettings{}, 17);
        qInfo("nearer %d", around.nearerPx);
        QVERIFY(!around.whole());
        QVERIFY(around.nearerPx > 50);
    }

    void outlineCutByTheStereoShadowIsNotWhole() {
        const Plate target = targetPlate(0.0);
        Prepared p;
        // No depth over the low-x 5 mm of the plate (u < 228 at z = 600), printed there.
        renderPrinted(p, {target},
                      [](cv::Mat& cloud) { cloud.colRange(0, 228).setTo(cv::Scalar::all(0)); });
        const auto around = surroundingsOf(inputFor(p, target, 0.0), PartialViewSettings{}, 17);
        qInfo("textured without depth %d", around.texturedNoDepthPx);
        QVERIFY(!around.whole());
        QCOMPARE(around.nearerPx, 0);
        // Without the left image there is no cue: the band reads as background.
        PartialViewInput blind = inputFor(p, target, 0.0);
        blind.left = nullptr;
        QVERIFY(surroundingsOf(blind, PartialViewSettings{}, 17).whole());
    }

    void outlineAtTheImageBorderIsNotWhole() {
        Plate target = targetPlate(0.0);
        target.centreMm = {-129.0, 0.0, 600.0};  // its low-x edge 4 px inside the image
        Prepared p;
        renderPrinted(p, {target});
        const auto around = surroundingsOf(inputFor(p, target, 0.0), PartialViewSettings{}, 17);
        QVERIFY(around.touchesBorder);
        QVERIFY(!around.whole());
    }

    void inconsistentInputIsRefused() {
        PartialViewLocator locator;
        PartialViewInput in;
        QVERIFY(!locator.locate(in, PartialViewSettings{}).ok());
        cv::Mat cloud(10, 10, CV_32FC3, cv::Scalar::all(0)), mask(10, 10, CV_8UC1, cv::Scalar(0)),
            labels(10, 10, CV_32S, cv::Scalar(0)), left(5, 5, CV_8UC1, cv::Scalar(0));
        in.cloud = &cloud;
        in.bandMask = &mask;
        in.labels = &labels;
        in.left = &left;  // of another size
        in.sizeMm = {120.0, 100.0};
        const auto r = locator.locate(in, PartialViewSettings{});
        QVERIFY(!r.ok());
        QVERIFY(r.error().find("one size") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(PartialViewTest)
#include "test_perception_partial_view.moc"
