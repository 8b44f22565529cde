// A scene camera with "depth": "matched": its cloud comes from the stereo pipeline run on the
// rendered pair (so it is the matcher's, not the ray-cast's), it measures the true surface
// under the optical axis, a focus makes the matcher match only its region at full quality, and
// the scene file's matched depth is checked as strictly as the rest of it.

#include "drivers/sim/Scene.h"
#include "drivers/sim/SimCell.h"

#include <QtTest>

#include <opencv2/core.hpp>

#include <cmath>

using namespace vgr;
using namespace vgr::sim;

namespace {

// The centre 4x4 pixels' median depth, or 0 when none matched.
double centreDepth(const Frame& f) {
    std::vector<float> z;
    for (int v = f.cloud.rows / 2 - 2; v < f.cloud.rows / 2 + 2; ++v)
        for (int u = f.cloud.cols / 2 - 2; u < f.cloud.cols / 2 + 2; ++u)
            if (f.cloud.at<cv::Vec3f>(v, u)[2] > 0.0f) z.push_back(f.cloud.at<cv::Vec3f>(v, u)[2]);
    if (z.empty()) return 0.0;
    std::sort(z.begin(), z.end());
    return z[z.size() / 2];
}

}  // namespace

class SimMatchedDepthTest : public QObject {
    Q_OBJECT
  private slots:
    void theCloudIsMatchedOnTheRenderedPair() {
        auto scene = loadScene(VGR_SCENES_DIR "/matched/paper-tracking.json");
        QVERIFY2(scene.ok(), scene.ok() ? "" : scene.error().c_str());
        QVERIFY(scene->camera.matchedDepth);
        QCOMPARE(scene->camera.matcher.minDisparity, 96);
        QCOMPARE(scene->camera.matcher.numDisparities, 160);
        auto cell = SimCell::create(scene.value(), 1);
        QVERIFY(cell->camera()->start().ok());
        const auto frames = cell->advanceTo(0.2);
        QVERIFY(!frames.empty());
        const Frame& f = *frames.back();
        const auto truth = cell->truthOfFrame(f.sequence);
        QVERIFY(truth && truth->centreDepthMm > 0.0);
        const double z = centreDepth(f);
        std::printf("centre: matched %.1f mm, true %.1f mm; matched pixels %.1f %%\n", z,
                    truth->centreDepthMm,
                    100.0 *
                        cv::countNonZero(f.cloud.reshape(1, f.cloud.rows * f.cloud.cols).col(2)) /
                        double(f.cloud.total()));
        QVERIFY(std::abs(z - truth->centreDepthMm) < 0.01 * truth->centreDepthMm);
        // The matcher leaves the leftmost minDisparity + numDisparities columns unmatched; the
        // ray-cast camera would not.
        std::vector<cv::Mat> xyz;
        cv::split(f.cloud(cv::Rect(0, 0, 200, 480)), xyz);
        QCOMPARE(cv::countNonZero(xyz[2]), 0);
    }

    void aFocusMatchesItsRegionAtFullQuality() {
        auto scene = loadScene(VGR_SCENES_DIR "/matched/paper-tracking.json");
        QVERIFY(scene.ok());
        auto cell = SimCell::create(scene.value(), 1);
        QVERIFY(cell->camera()->start().ok());
        stereo::StereoFocus focus;
        focus.region = cv::Rect(280, 200, 80, 80);
        const double fb = 1000.0 * 90.0;
        // A band that holds no surface of the scene: the region then keeps the half-resolution
        // match, and the frame is still measured.
        focus.minDisparity = static_cast<int>(fb / 370.0) + 5;
        focus.maxDisparity = focus.minDisparity + 10;
        cell->setStereoFocus(focus);
        const auto frames = cell->advanceTo(0.2);
        QVERIFY(!frames.empty());
        const auto truth = cell->truthOfFrame(frames.back()->sequence);
        const double z = centreDepth(*frames.back());
        std::printf("focused, band off the surface: centre %.1f mm, true %.1f mm\n", z,
                    truth->centreDepthMm);
        QVERIFY(std::abs(z - truth->centreDepthMm) < 0.02 * truth->centreDepthMm);
    }

    void aFocusOnTheSurfaceKeepsItMeasured() {
        auto scene = loadScene(VGR_SCENES_DIR "/matched/paper-tracking.json");
        QVERIFY(scene.ok());
        auto cell = SimCell::create(scene.value(), 1);
        QVERIFY(cell->camera()->start().ok());
        auto first = cell->advanceTo(0.1);
        QVERIFY(!first.empty());
        const double zTrue = cell->truthOfFrame(first.back()->sequence)->centreDepthMm;
        stereo::StereoFocus focus;
        focus.region = cv::Rect(280, 200, 80, 80);
        const double fb = 1000.0 * 90.0;
        focus.minDisparity = static_cast<int>(std::floor(fb / (zTrue + 40.0)));
        focus.maxDisparity = static_cast<int>(std::ceil(fb / (zTrue - 40.0)));
        cell->setStereoFocus(focus);
        const auto frames = cell->advanceTo(0.2);
        QVERIFY(!frames.empty());
        const Frame& f = *frames.back();
        const auto matchedIn = [](const cv::Mat& cloud) {
            std::vector<cv::Mat> xyz;
            cv::split(cloud, xyz);
            return cv::countNonZero(xyz[2]);
        };
        const int inRegion = matchedIn(f.cloud(focus.region));
        const int inFrame = matchedIn(f.cloud);
        const double z = centreDepth(f);
        std::printf(
            "focused on the surface: centre %.1f mm (true %.1f), region %d of %d matched, "
            "frame %d\n",
            z, cell->truthOfFrame(f.sequence)->centreDepthMm, inRegion, focus.region.area(),
            inFrame);
        // Measured: 775.0 mm for 772.0 (SGBM's sub-pixel lean, 0.4 %), the region 99 % matched.
        QVERIFY(std::abs(z - cell->truthOfFrame(f.sequence)->centreDepthMm) < 5.0);
        QVERIFY(inRegion > 0.95 * focus.region.area());
    }

    void matchedDepthIsCheckedWithTheScene() {
        const std::string base =
            R"({"name": "m", "table": {"surface": "printed"}, "objects": [], "camera": )";
        const auto problems = [&](const std::string& camera) {
            auto s = parseScene(base + camera + "}", "s.json");
            return s ? std::string("(accepted)") : s.error();
        };
        const std::string accepted =
            problems(R"({"depth": "matched", "matcher": {"minDisparity": 32}})");
        QVERIFY2(accepted == "(accepted)", accepted.c_str());
        QVERIFY(problems(R"({"depth": "stereo"})")
                    .find("s.json: camera.depth: unknown value 'stereo' (expected one of: "
                          "ray-cast, matched)") != std::string::npos);
        QVERIFY(problems(R"({"matcher": {}})").find("s.json: camera.matcher: only with") !=
                std::string::npos);
        QVERIFY(problems(R"({"depth": "matched", "matcher": {"blockSize": 4}})")
                    .find("s.json: camera.matcher.blockSize: out of range: must be odd") !=
                std::string::npos);
        QVERIFY(problems(R"({"depth": "matched", "distortion_left": [0.1, 0, 0, 0, 0]})")
                    .find("s.json: camera.depth: out of range: \"matched\" needs a rectified "
                          "pair") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(SimMatchedDepthTest)
#include "test_sim_matched_depth.moc"
