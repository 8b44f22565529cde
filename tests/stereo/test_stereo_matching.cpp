// The stereo pipeline on synthetic rectified pairs whose disparity is known: every OpenCV
// matcher finds it, the 16x fixed point and the minDisparity - 1 sentinel are undone, and the
// cloud is the reprojection in mm with unmatched points (0, 0, 0).

#include "core/stereo/StereoPipeline.h"

#include <QtTest>

#include "tests/stereo/SyntheticPair.h"
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace vgr;
using namespace vgr::stereo;
using vgr::stereo::test::Layer;
using vgr::stereo::test::makeLayeredPair;

namespace {

Intrinsics pinhole() {
    Intrinsics k;
    k.width = 320;
    k.height = 240;
    k.fx = k.fy = 500.0;
    k.cx = 159.5;
    k.cy = 119.5;
    k.baselineMm = 100.0;
    return k;
}

// The matching tests' view of the truth: the image border and the depth edges kept 8 and 4 px away.
test::TruthFigures judge(const StereoResult& r, const test::SyntheticPair& p, int leftBorder) {
    return test::judgeAgainstTruth(r.disparity, r.valid, p, leftBorder, 8, 4);
}

test::SyntheticPair twoLayers() {
    return makeLayeredPair(cv::Size(320, 240), 20.0, {{cv::Rect(150, 70, 100, 90), 40.0}}, 7);
}

std::unique_ptr<StereoPipeline> pipelineFor(MatcherAlgorithm algorithm, int numDisparities = 64,
                                            int minDisparity = 0) {
    StereoMatcherSettings s;
    s.algorithm = algorithm;
    s.numDisparities = numDisparities;
    s.minDisparity = minDisparity;
    s.blockSize = algorithm == MatcherAlgorithm::Bm ? 11 : 5;
    auto p = StereoPipeline::create(StereoRectification::alreadyRectified(pinhole()), s);
    if (!p) qFatal("%s", p.error().c_str());
    return std::move(p).value();
}

}  // namespace

class StereoMatchingTest : public QObject {
    Q_OBJECT
  private slots:
    void everyMatcherFindsTheKnownDisparity_data() {
        QTest::addColumn<int>("algorithm");
        QTest::addColumn<double>("minValidShare");
        QTest::newRow("sgbm") << static_cast<int>(MatcherAlgorithm::Sgbm) << 0.995;
        QTest::newRow("hh") << static_cast<int>(MatcherAlgorithm::SgbmHH) << 0.995;
        QTest::newRow("3way") << static_cast<int>(MatcherAlgorithm::Sgbm3Way) << 0.995;
        QTest::newRow("bm") << static_cast<int>(MatcherAlgorithm::Bm) << 0.995;
    }
    void everyMatcherFindsTheKnownDisparity() {
        QFETCH(int, algorithm);
        QFETCH(double, minValidShare);
        const auto pair = twoLayers();
        auto pipeline = pipelineFor(static_cast<MatcherAlgorithm>(algorithm));
        StereoResult r;
        QVERIFY(pipeline->process(pair.left, pair.right, r).ok());
        const test::TruthFigures f = judge(r, pair, 64 + 8);
        std::printf("%s: valid %.4f, bad>1px %.4f, mean error %.3f px\n",
                    toString(static_cast<MatcherAlgorithm>(algorithm)).c_str(), f.matchedShare,
                    f.badShare, f.meanErrorPx);
        QVERIFY2(f.matchedShare >= minValidShare, "too few pixels matched");
        // Measured: 0.9993 to 0.9994 valid, no pixel off by more than 1 px, mean error 0.002 px
        // (SGBM) and 0.038 px (BM).
        QVERIFY2(f.badShare <= 0.001, "too many matches more than 1 px off");
        QVERIFY2(f.meanErrorPx <= 0.05, "disparity is off (the 16x fixed point undone?)");
    }

    // The disparity is in pixels, not OpenCV's 16x fixed point: the near layer reads 40, the
    // background 20, and a fractional disparity survives.
    void disparityIsInPixelsWithItsFraction() {
        const auto pair =
            makeLayeredPair(cv::Size(320, 240), 20.0, {{cv::Rect(150, 70, 100, 90), 37.5}}, 3);
        auto pipeline = pipelineFor(MatcherAlgorithm::Sgbm);
        StereoResult r;
        QVERIFY(pipeline->process(pair.left, pair.right, r).ok());
        const cv::Rect inner(170, 90, 60, 50);
        const double near = cv::mean(r.disparity(inner), r.valid(inner))[0];
        const double far =
            cv::mean(r.disparity(cv::Rect(80, 180, 60, 40)), r.valid(cv::Rect(80, 180, 60, 40)))[0];
        std::printf("near %.3f px (true 37.5), far %.3f px (true 20)\n", near, far);
        // Measured: 37.456 and 20.001.
        QVERIFY(std::abs(near - 37.5) < 0.08);
        QVERIFY(std::abs(far - 20.0) < 0.01);
    }

    // With minDisparity 16, OpenCV marks unmatched pixels (16 - 1) x 16 = 240: read as a match
    // that would be a point at 15 px of disparity. Those pixels must be invalid and (0, 0, 0).
    void theSentinelOfAShiftedBandIsNoMatch() {
        const auto pair = twoLayers();
        auto pipeline = pipelineFor(MatcherAlgorithm::Sgbm, 48, 16);
        StereoResult r;
        QVERIFY(pipeline->process(pair.left, pair.right, r).ok());
        // The left border, narrower than the search, is never matched.
        const cv::Rect border(0, 0, 40, 240);
        QCOMPARE(cv::countNonZero(r.valid(border)), 0);
        for (int v = 0; v < 240; v += 7)
            for (int u = 0; u < 40; u += 3) {
                QCOMPARE(r.disparity.at<float>(v, u), 0.0f);
                QVERIFY(r.cloud.at<cv::Vec3f>(v, u) == cv::Vec3f(0, 0, 0));
            }
        // No matched pixel carries a disparity below the band.
        double lo = 0, hi = 0;
        cv::minMaxLoc(r.disparity, &lo, &hi, nullptr, nullptr, r.valid);
        std::printf("matched disparities %.2f to %.2f px, band 16 to 63\n", lo, hi);
        QVERIFY(lo >= 16.0);
        const test::TruthFigures f = judge(r, pair, 64 + 8);
        QVERIFY(f.matchedShare > 0.97 && f.badShare < 0.01);
    }

    // z = f B / d, x = (u - cx) z / f, y = (v - cy) z / f, in mm.
    void theCloudIsTheReprojectionInMillimetres() {
        const auto pair = twoLayers();
        auto pipeline = pipelineFor(MatcherAlgorithm::Sgbm);
        StereoResult r;
        QVERIFY(pipeline->process(pair.left, pair.right, r).ok());
        QCOMPARE(r.cloud.type(), CV_32FC3);
        QCOMPARE(r.cloud.size(), pair.left.size());
        const Intrinsics k = pinhole();
        int checked = 0;
        double worstZ = 0.0;
        for (int v = 90; v < 140; v += 5)
            for (int u = 170; u < 230; u += 5) {
                if (!r.valid.at<std::uint8_t>(v, u)) continue;
                const cv::Vec3f p = r.cloud.at<cv::Vec3f>(v, u);
                const double d = r.disparity.at<float>(v, u);
                const double z = k.fx * k.baselineMm / d;
                QVERIFY(std::abs(p[2] - z) < 1e-3 * z);
                QVERIFY(std::abs(p[0] - (u - k.cx) * z / k.fx) < 1e-3 * z);
                QVERIFY(std::abs(p[1] - (v - k.cy) * z / k.fy) < 1e-3 * z);
                worstZ = std::max(worstZ, std::abs(p[2] - 1250.0));
                ++checked;
            }
        // The near layer is at 500 * 100 / 40 = 1250 mm.
        std::printf("%d points checked, largest depth error on the near layer %.2f mm\n", checked,
                    worstZ);
        QVERIFY(checked > 100);
        QVERIFY(worstZ < 3.0);  // measured 1.95 mm (0.06 px of disparity)
        // Unmatched points are (0, 0, 0), never OpenCV's 10000 mm "missing" depth.
        for (int v = 0; v < 240; ++v)
            for (int u = 0; u < 320; ++u)
                if (!r.valid.at<std::uint8_t>(v, u))
                    QVERIFY(r.cloud.at<cv::Vec3f>(v, u) == cv::Vec3f(0, 0, 0));
    }

    // The reprojection is OpenCV's (cv::reprojectImageTo3D) on matched pixels, for a Q with
    // every term stereoRectify can give (the right camera's own cx) and a map's offset.
    void theReprojectionIsOpenCvsOnMatchedPixels() {
        const cv::Mat q = (cv::Mat_<double>(4, 4) << 1, 0, 0, -331.2, 0, 1, 0, -228.7, 0, 0, 0,
                           1012.5, 0, 0, 1.0 / 90.0, -(331.2 - 325.9) / 90.0);
        cv::Mat disparity(60, 80, CV_32F), valid(60, 80, CV_8U);
        cv::RNG rng(7);
        rng.fill(disparity, cv::RNG::UNIFORM, 20.0, 160.0);
        rng.fill(valid, cv::RNG::UNIFORM, 0, 2);
        valid *= 255;
        const cv::Point offset(200, 150);
        cv::Mat cloud, expected;
        reprojectToCloud(disparity, valid, q, offset, cloud);
        cv::Mat shift = cv::Mat::eye(4, 4, CV_64F);
        shift.at<double>(0, 3) = offset.x;
        shift.at<double>(1, 3) = offset.y;
        cv::reprojectImageTo3D(disparity, expected, q * shift, false, CV_32F);
        double worst = 0.0;
        for (int v = 0; v < disparity.rows; ++v)
            for (int u = 0; u < disparity.cols; ++u) {
                const cv::Vec3f p = cloud.at<cv::Vec3f>(v, u);
                if (!valid.at<std::uint8_t>(v, u)) {
                    QVERIFY(p == cv::Vec3f(0, 0, 0));
                    continue;
                }
                const cv::Vec3f e = expected.at<cv::Vec3f>(v, u);
                worst = std::max(worst, cv::norm(p - e) / cv::norm(e));
            }
        QVERIFY2(worst < 1e-5, qPrintable(QString::number(worst)));
    }

    // The focus region at full quality in its band, the rest at half resolution: inside the
    // region as good as the full-frame match, outside it still the right depth, coarser.
    void aFocusedMatchIsFullQualityInItsRegion() {
        const auto pair = twoLayers();
        auto full = pipelineFor(MatcherAlgorithm::Sgbm);
        auto focused = pipelineFor(MatcherAlgorithm::Sgbm);
        StereoResult a, b;
        QVERIFY(full->process(pair.left, pair.right, a).ok());
        StereoFocus focus;
        focus.region = cv::Rect(140, 60, 120, 110);  // the near layer and a little around it
        focus.minDisparity = 35;
        focus.maxDisparity = 45;
        QVERIFY(focused->processFocused(pair.left, pair.right, focus, {}, b).ok());
        QCOMPARE(b.matchedRegion, focus.region);
        cv::Mat inRegion(pair.left.size(), CV_8U, cv::Scalar(0)), outside;
        inRegion(focus.region).setTo(255);
        cv::bitwise_not(inRegion, outside);
        const auto judgeIn = [&](const StereoResult& r, const cv::Mat& mask) {
            test::SyntheticPair masked = pair;
            // A new buffer: assigning the expression would write into pair.visible's own.
            cv::bitwise_and(pair.visible, mask, masked.visible = cv::Mat());
            return judge(r, masked, 64 + 8);
        };
        const test::TruthFigures fullIn = judgeIn(a, inRegion), focusedIn = judgeIn(b, inRegion);
        const test::TruthFigures focusedOut = judgeIn(b, outside);
        std::printf(
            "in the region: full valid %.4f bad %.4f err %.3f; focused valid %.4f bad "
            "%.4f err %.3f; outside (half resolution): valid %.4f bad>1px %.4f err "
            "%.3f; times %.1f ms against %.1f ms\n",
            fullIn.matchedShare, fullIn.badShare, fullIn.meanErrorPx, focusedIn.matchedShare,
            focusedIn.badShare, focusedIn.meanErrorPx, focusedOut.matchedShare, focusedOut.badShare,
            focusedOut.meanErrorPx, b.timing.totalMs(), a.timing.totalMs());
        // In the region: the near layer (in the band) and the background around it (not in
        // it: kept from the half-resolution match).
        QVERIFY(focusedIn.matchedShare >= fullIn.matchedShare - 0.01);
        QVERIFY(focusedIn.badShare <= fullIn.badShare + 0.01);
        // Measured: 0.9995 valid, mean error 0.003 px (this pair's disparities are even).
        QVERIFY(focusedOut.matchedShare > 0.99);
        QVERIFY(focusedOut.meanErrorPx < 0.02);
    }

    void aPairOfTheWrongSizeIsRefusedSayingWhy() {
        auto pipeline = pipelineFor(MatcherAlgorithm::Sgbm);
        StereoResult r;
        const cv::Mat small(200, 300, CV_8U, cv::Scalar(0)), colour(240, 320, CV_8UC3);
        const Status s = pipeline->process(small, small, r);
        QVERIFY(!s.ok());
        QCOMPARE(QString::fromStdString(s.message()),
                 QString("left image is 300x200 CV_8UC1, expected 320x240 CV_8UC1"));
        const cv::Mat fine(240, 320, CV_8U, cv::Scalar(0));
        QVERIFY(pipeline->process(fine, colour, r)
                    .message()
                    .find("right image is 320x240 "
                          "CV_8UC3") == 0);
    }

    void badSettingsAreRefusedNamingTheField() {
        StereoMatcherSettings s;
        s.numDisparities = 100;
        auto p = StereoPipeline::create(StereoRectification::alreadyRectified(pinhole()), s);
        QVERIFY(!p);
        QCOMPARE(QString::fromStdString(p.error()),
                 QString("stereo matcher: numDisparities: must be a positive multiple of 16 "
                         "(got 100)"));
    }
};

QTEST_APPLESS_MAIN(StereoMatchingTest)
#include "test_stereo_matching.moc"
