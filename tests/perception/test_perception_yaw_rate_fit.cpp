// The yaw-rate fit that the control's angular feed-forward takes: a turning target's rate is
// found within a few percent from noisy yaws, a still one gets no rate (also while the camera
// turns over it), and a hide or too short a history gives none.

#include "core/perception/YawRateFit.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace vgr;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFrameS = 1.0 / 30.0;

// The fraction of frames from the 10th on that gave a rate, and the last rate given, for a
// target turning at `rateDegS` seen by a camera turning at `cameraDegS`, with yaw noise
// `noiseDeg` (one sigma).
struct Run {
    double givenFraction = 0.0;
    double lastRateDegS = std::nan("");
};
Run run(double rateDegS, double cameraDegS, double noiseDeg, unsigned seed, int frames = 90) {
    YawRateFit fit;
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseDeg * kDeg);
    Run r;
    int given = 0;
    for (int k = 0; k < frames; ++k) {
        const double t = k * kFrameS;
        if (k > 0) fit.cameraTurned(-cameraDegS * kDeg * kFrameS);
        // The image yaw: the target's own turn less the camera's.
        fit.add(t, (rateDegS - cameraDegS) * kDeg * t + 0.3 + noise(rng));
        const auto rate = fit.rateRadS(t);
        if (k >= 10 && rate) ++given;
        if (rate) r.lastRateDegS = *rate / kDeg;
    }
    r.givenFraction = static_cast<double>(given) / (frames - 10);
    return r;
}

}  // namespace

class TestYawRateFit : public QObject {
    Q_OBJECT
  private slots:
    void aTurningTargetsRateIsFound() {
        for (double rate : {-60.0, -20.0, 10.0, 40.0}) {
            const Run r = run(rate, 0.0, 0.3, 1);
            QVERIFY2(r.givenFraction == 1.0, qPrintable(QString::number(rate)));
            QVERIFY2(std::abs(r.lastRateDegS - rate) <= 0.05 * std::abs(rate) + 0.5,
                     qPrintable(QString("%1 deg/s fitted as %2").arg(rate).arg(r.lastRateDegS)));
        }
    }

    // The camera follows the turning target: the image yaw stays put, the rate is the target's.
    void theCamerasOwnTurnIsNotTheTargets() {
        const Run following = run(30.0, 30.0, 0.3, 2);
        QCOMPARE(following.givenFraction, 1.0);
        QVERIFY(std::abs(following.lastRateDegS - 30.0) <= 2.0);
        // The camera turns over a still target: the image yaw turns, but the fit sees the
        // still target's noise, frame for frame (the same seeds as a still camera).
        for (unsigned seed = 1; seed <= 20; ++seed)
            QVERIFY(std::abs(run(0.0, 25.0, 0.3, seed).givenFraction -
                             run(0.0, 0.0, 0.3, seed).givenFraction) <= 0.013);
    }

    // A still target: the fitted slope is noise, within three standard errors but for a few
    // frames in a thousand (0.27 % for a Gaussian slope).
    void aStillTargetGetsNoRate() {
        double given = 0.0;
        for (unsigned seed = 1; seed <= 20; ++seed) given += run(0.0, 0.0, 0.3, seed).givenFraction;
        given /= 20.0;
        QVERIFY2(given <= 0.02, qPrintable(QString("a rate on %1 of the frames").arg(given)));
    }

    void aHideOrAShortHistoryGivesNone() {
        YawRateFit fit;
        for (int k = 0; k < 5; ++k) fit.add(k * kFrameS, 0.5 * k * kFrameS);
        QVERIFY(!fit.rateRadS(4 * kFrameS));  // five views are too few
        for (int k = 5; k < 20; ++k) fit.add(k * kFrameS, 0.5 * k * kFrameS);
        QVERIFY(fit.rateRadS(19 * kFrameS));
        QVERIFY(std::abs(*fit.rateRadS(19 * kFrameS) - 0.5) < 1e-9);
        QVERIFY(!fit.rateRadS(19 * kFrameS + 0.2));  // hidden since: the rate is not reported
        fit.reset();
        QVERIFY(!fit.rateRadS(19 * kFrameS));
        fit.add(0.0, 0.0);
        fit.add(0.0, 1.0);  // a time that does not advance is refused
        fit.add(std::nan(""), 1.0);
        QVERIFY(!fit.rateRadS(0.0));
    }

    // Across the yaw's wrap (+pi to -pi) the fit sees a continuous turn.
    void theWrapIsNotATurn() {
        YawRateFit fit;
        for (int k = 0; k < 15; ++k)
            fit.add(k * kFrameS, std::remainder(std::numbers::pi - 0.2 + 1.0 * k * kFrameS,
                                                2.0 * std::numbers::pi));
        const auto rate = fit.rateRadS(14 * kFrameS);
        QVERIFY(rate);
        QVERIFY(std::abs(*rate - 1.0) < 1e-9);
    }
};

QTEST_APPLESS_MAIN(TestYawRateFit)
#include "test_perception_yaw_rate_fit.moc"
