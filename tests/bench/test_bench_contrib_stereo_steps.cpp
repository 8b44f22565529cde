// The opencv_contrib steps vgr-bench --stereo judges (ContribStereoSteps.h), on a synthetic pair
// whose disparity is known, searched in a band that does not start at 0: what they give is the
// full frame's disparity in pixels, with the stereo module's quirks undone (its search from 0
// whatever minDisparity says, StereoBinaryBM's 8-bit map at twice the disparity) and the WLS
// filter's fixed point turned into pixels as the product's matchers' is.

#include "core/stereo/StereoPipeline.h"

#include <QtTest>

#include "tests/bench/ContribStereoSteps.h"
#include "tests/stereo/SyntheticPair.h"
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>

using namespace vgr;
using namespace vgr::bench;
using namespace vgr::stereo;

namespace {

constexpr int kMinDisparity = 48;
constexpr int kNumDisparities = 64;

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

// A background at 60 px and a nearer rectangle at 90 px: both inside the band 48..111.
test::SyntheticPair bandPair() {
    return test::makeLayeredPair(cv::Size(320, 240), 60.0, {{cv::Rect(170, 70, 100, 90), 90.0}},
                                 11);
}

StereoMatcherSettings bandSettings() {
    StereoMatcherSettings s;
    s.numDisparities = kNumDisparities;
    s.minDisparity = kMinDisparity;
    s.blockSize = 5;
    return s;
}

struct Figures : test::TruthFigures {
    int outsideBand = 0;  // matched pixels whose disparity is not in the band searched
};

// Judged where the truth is defined: pixels both cameras see, right of the search range and
// away from the depth edges and the image's border.
Figures judge(const StereoResult& r, const test::SyntheticPair& p) {
    Figures f;
    static_cast<test::TruthFigures&>(f) = test::judgeAgainstTruth(
        r.disparity, r.valid, p, kMinDisparity + kNumDisparities + 12, 12, 6);
    for (int v = 0; v < p.left.rows; ++v)
        for (int u = 0; u < p.left.cols; ++u) {
            if (!r.valid.at<std::uint8_t>(v, u)) continue;
            const float d = r.disparity.at<float>(v, u);
            if (d < kMinDisparity || d > kMinDisparity + kNumDisparities) ++f.outsideBand;
        }
    return f;
}

Figures run(const char* name, const StereoStep& step) {
    const auto pair = bandPair();
    StereoResult r;
    step(pair.left, pair.right, r);
    const Figures f = judge(r, pair);
    std::printf("%s: matched %.4f, bad>1px %.4f, mean error %.3f px, outside the band %d\n", name,
                f.matchedShare, f.badShare, f.meanErrorPx, f.outsideBand);
    return f;
}

}  // namespace

class ContribStereoStepsTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { cv::setNumThreads(2); }

    void theWlsFilteredSgbmIsInPixelsOfTheBand() {
        const auto k = pinhole();
        const Figures f =
            run("sgbm + wls", wlsFilteredSgbmStep(StereoRectification::alreadyRectified(k),
                                                  bandSettings(), WlsOptions{}));
        QCOMPARE(f.outsideBand, 0);
        QVERIFY2(f.matchedShare >= 0.99, "the filter leaves holes where the truth is plain");
        QVERIFY2(f.badShare <= 0.01, "too many matches more than 1 px off");
        QVERIFY2(f.meanErrorPx <= 0.2, "disparity is off (the 16x fixed point undone?)");
    }

    void theBinarySgbmSearchesTheBandNotFromZero() {
        const auto k = pinhole();
        const Figures f =
            run("binary sgbm",
                binarySgbmStep(StereoRectification::alreadyRectified(k), bandSettings()));
        QCOMPARE(f.outsideBand, 0);
        QVERIFY2(f.matchedShare >= 0.95, "too few pixels matched");
        QVERIFY2(f.badShare <= 0.01,
                 "too many matches more than 1 px off (minDisparity added "
                 "twice, or not at all?)");
        QVERIFY2(f.meanErrorPx <= 0.2, "disparity is off (the 16x fixed point undone?)");
    }

    void theBinaryBmIsInPixelsOfTheBand() {
        const auto k = pinhole();
        const Figures f = run(
            "binary bm", binaryBmStep(StereoRectification::alreadyRectified(k), bandSettings(), 9));
        QCOMPARE(f.outsideBand, 0);
        QVERIFY2(f.badShare <= 0.05,
                 "too many matches more than 1 px off (its 8-bit scale "
                 "or minDisparity not undone?)");
    }
};

QTEST_APPLESS_MAIN(ContribStereoStepsTest)
#include "test_bench_contrib_stereo_steps.moc"
