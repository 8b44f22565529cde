// The stereo camera's focused matching, on a recorded sequence of rectified 640x480 pairs (a
// textured target moving over a textured background, written as PNG files and played through
// the stereo:files: source): with the tracker's prediction as its focus, the driver matches the
// target's region and disparity band at full quality and the full frame at 1/4 resolution,
// as the simulated matching camera does. Judged as vgr-bench --stereo judges: inside the
// target's region (its outline + 12 px, the pixels whose truth is within 8 px of the target's
// disparity, unmatched counted as bad), the bad-pixel rate (> 1 px) is no worse than the full
// frame's with the same parameters, and the whole stereo step (remap, match, reproject) per
// frame is faster.

#include "core/perception/TargetObservation.h"
#include "core/stereo/StereoFocusPrediction.h"
#include "drivers/DriverFactory.h"
#include "drivers/stereo/StereoCamera.h"

#include <QTemporaryDir>
#include <QtTest>

#include "tests/stereo/SyntheticPair.h"
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <thread>

using namespace vgr;
using namespace vgr::stereo;

namespace {

constexpr int kPairs = 12;
constexpr int kFramesJudged = 22;                // pairs 1 to 11, twice
constexpr double kBackgroundDisparityPx = 72.0;  // 1250 mm at f 1000 px, baseline 90 mm
constexpr double kTargetDisparityPx = 110.0;     // 818 mm
constexpr int kStepPx = 3;                       // the target's motion per frame
const cv::Size kSize(640, 480);
const char* kOptions = "rectified=1000,319.5,239.5,90&size=640x480";

cv::Rect targetOf(int pair) { return {220 + kStepPx * pair, 170, 150, 120}; }

struct Recorded {
    std::vector<test::SyntheticPair> pairs;
    QTemporaryDir dir;
};

void writePairs(Recorded& r) {
    for (int i = 0; i < kPairs; ++i) {
        r.pairs.push_back(test::makeLayeredPair(kSize, kBackgroundDisparityPx,
                                                {{targetOf(i), kTargetDisparityPx}}, 40 + i));
        char name[64];
        std::snprintf(name, sizeof name, "/left%04d.png", i);
        cv::imwrite(r.dir.path().toStdString() + name, r.pairs.back().left);
        std::snprintf(name, sizeof name, "/right%04d.png", i);
        cv::imwrite(r.dir.path().toStdString() + name, r.pairs.back().right);
    }
}

// What the tracker reports after a frame: the target's blob and depth, and its motion.
TargetObservation observationOf(int pair, const Intrinsics& k, double frameIntervalS) {
    TargetObservation o;
    o.status = TargetStatus::Locked;
    CandidateExplanation chosen;
    chosen.chosen = true;
    chosen.bbox = targetOf(pair);
    o.explanation.candidates.push_back(chosen);
    const double z = k.fx * k.baselineMm / kTargetDisparityPx;
    o.pose.translation() = Eigen::Vector3d(0, 0, z);
    o.velocityMmS = Eigen::Vector3d(kStepPx * z / k.fx / frameIntervalS, 0, 0);
    return o;
}

// vgr-bench --stereo's region figure: bad (> 1 px, or unmatched) over the target's pixels.
double regionBadShare(const StereoView& view, const test::SyntheticPair& truth, int pair) {
    const cv::Rect region =
        (targetOf(pair) + cv::Size(24, 24) - cv::Point(12, 12)) & cv::Rect(cv::Point(), kSize);
    int judged = 0, bad = 0;
    for (int v = region.y; v < region.br().y; ++v)
        for (int u = region.x; u < region.br().x; ++u) {
            const float t = truth.disparity.at<float>(v, u);
            if (!truth.visible.at<std::uint8_t>(v, u) || std::abs(t - kTargetDisparityPx) > 8.0)
                continue;
            ++judged;
            const float d = view.disparity.at<float>(v, u);
            if (d <= 0.0f || std::abs(d - t) > 1.0f) ++bad;
        }
    return judged ? static_cast<double>(bad) / judged : 1.0;
}

struct RunFigures {
    std::vector<double> stepMs;
    double regionBad = 0.0;  // mean over the frames
    int focusedFrames = 0;
};

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

// Plays the sequence through the driver and judges kFramesJudged frames; `focused`: after
// each frame the tracker's prediction becomes the camera's focus, as the runtime does.
RunFigures run(const Recorded& r, bool focused) {
    RunFigures f;
    DriverOptions options;
    options.clock = [] { return 0.0; };
    const std::string dir = r.dir.path().toStdString();
    // At 5 pairs a second even the full-frame match keeps up on a loaded machine: every pair
    // is matched, none skipped.
    auto drivers = makeDrivers(
        "stereo:files:" + dir + "/left%04d.png," + dir + "/right%04d.png@5?" + kOptions, options);
    if (!drivers) qFatal("%s", drivers.error().c_str());
    Camera& camera = *drivers->camera;
    StereoMatching* matching = camera.stereoMatching();
    if (!matching) qFatal("the stereo camera has no StereoMatching face");
    if (Status s = camera.start(); !s) qFatal("%s", s.message().c_str());
    std::uint64_t seen = 0;
    double badSum = 0.0;
    int judged = 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (judged < kFramesJudged && std::chrono::steady_clock::now() < end) {
        const auto view = matching->newestStereoView();
        if (!view || view->frameSequence == seen) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            continue;
        }
        if (view->frameSequence != seen + 1 && seen != 0)
            qWarning("frames %llu to %llu not seen", static_cast<unsigned long long>(seen + 1),
                     static_cast<unsigned long long>(view->frameSequence - 1));
        seen = view->frameSequence;
        const int pair = static_cast<int>((view->frameSequence - 1) % kPairs);
        if (focused)
            matching->setStereoFocus(
                predictFocus(observationOf(pair, camera.intrinsics(), matching->frameIntervalS()),
                             camera.intrinsics(), matching->frameIntervalS()));
        // Pair 0 is where the sequence starts again, the target 36 px back from where the
        // track predicts it: a jump no tracker foresees (it re-acquires), judged in neither run.
        if (pair == 0) continue;
        if (focused && view->focusRegion.empty()) continue;
        if (!view->focusRegion.empty()) ++f.focusedFrames;
        f.stepMs.push_back(view->timing.totalMs());
        badSum += regionBadShare(*view, r.pairs[static_cast<std::size_t>(pair)], pair);
        ++judged;
    }
    camera.stop();
    f.regionBad = judged ? badSum / judged : 1.0;
    return f;
}

}  // namespace

class StereoCameraFocusTest : public QObject {
    Q_OBJECT
  private slots:
    void focusedFramesAreAsGoodAtTheTargetAndFaster() {
        Recorded r;
        QVERIFY(r.dir.isValid());
        writePairs(r);
        const RunFigures full = run(r, false);
        const RunFigures focused = run(r, true);
        QCOMPARE(static_cast<int>(full.stepMs.size()), kFramesJudged);
        QCOMPARE(static_cast<int>(focused.stepMs.size()), kFramesJudged);
        QCOMPARE(full.focusedFrames, 0);
        QCOMPARE(focused.focusedFrames, kFramesJudged);
        const double fullMedian = percentile(full.stepMs, 0.5),
                     fullP95 = percentile(full.stepMs, 0.95);
        const double focusedMedian = percentile(focused.stepMs, 0.5),
                     focusedP95 = percentile(focused.stepMs, 0.95);
        const double badRatio = focused.regionBad / std::max(full.regionBad, 1e-9);
        std::printf(
            "640x480, 128 disparities, SGBM block 5, %d frames each: full frame median %.1f ms "
            "p95 %.1f ms, region bad > 1 px %.4f; focused median %.1f ms p95 %.1f ms, region bad "
            "%.4f; region bad ratio %.3f, median ratio %.2f, p95 ratio %.2f\n",
            kFramesJudged, fullMedian, fullP95, full.regionBad, focusedMedian, focusedP95,
            focused.regionBad, badRatio, focusedMedian / fullMedian, focusedP95 / fullP95);
        QVERIFY2(badRatio <= 1.0, "the focused match must be no worse at the target");
        // Measured 0.12-0.16 with the frame at 1/4 (0.23-0.34 at 1/2).
        QVERIFY2(focusedMedian < 0.35 * fullMedian, "the focused stereo step must be faster");
        QVERIFY2(focusedP95 < fullP95, "the focused stereo step's p95 must be lower");
    }
};

QTEST_GUILESS_MAIN(StereoCameraFocusTest)
#include "test_stereo_camera_focus.moc"
