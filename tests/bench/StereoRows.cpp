#include "tests/bench/StereoRows.h"

#include "core/stereo/DisparityEvaluation.h"
#include "core/stereo/StereoPipeline.h"
#include "drivers/sim/Scene.h"
#include "drivers/sim/SimCell.h"
#include "drivers/sim/StereoRenderer.h"

#include "tests/bench/ContribStereoSteps.h"
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vgr::bench {

namespace {

using namespace vgr::stereo;

constexpr double kStandoffMm = 600.0;
constexpr int kMinDisparity = 64;    // 128 disparities from 64: 470 to 1400 mm at f 1000, B 90
constexpr int kBandPx = 8;           // the focus band: the target's disparity +- 8 px (+-32 mm)
constexpr int kRegionMarginPx = 12;  // around the target's outline, as a prediction would be

struct TruthFrame {
    cv::Mat left, right;
    cv::Mat disparity;  // CV_32F, the true disparity, 0 = no surface or not seen by the right
    StereoFocus focus;  // the target's region and band, from the truth
};

// Left pixels the right camera does not see (behind a nearer surface, or off its image) have
// no true match: their truth is cleared, as Middlebury's "non-occluded" masks do.
void clearOccluded(cv::Mat& disparity) {
    for (int v = 0; v < disparity.rows; ++v) {
        float* d = disparity.ptr<float>(v);
        std::vector<float> nearest(static_cast<std::size_t>(disparity.cols), 0.0f);
        for (int u = 0; u < disparity.cols; ++u) {
            const int x = static_cast<int>(std::lround(u - d[u]));
            if (d[u] > 0.0f && x >= 0)
                nearest[static_cast<std::size_t>(x)] =
                    std::max(nearest[static_cast<std::size_t>(x)], d[u]);
        }
        for (int u = 0; u < disparity.cols; ++u) {
            const int x = static_cast<int>(std::lround(u - d[u]));
            if (x < 0 || d[u] < nearest[static_cast<std::size_t>(x)] - 1.0f) d[u] = 0.0f;
        }
    }
}

std::vector<TruthFrame> renderFrames(int count, std::string& problem) {
    std::vector<TruthFrame> out;
    auto loaded = sim::loadBuiltinScene("paper-tracking");
    if (!loaded) {
        problem = loaded.error();
        return out;
    }
    sim::Scene scene = loaded.value();
    scene.camera.width = 640;
    scene.camera.height = 480;
    scene.camera.focalPx = 1000.0;
    sim::SimCell cell(scene, 1);
    sim::StereoRenderer renderer(scene);
    const Intrinsics k = renderer.intrinsics();
    const double fb = k.fx * k.baselineMm;
    for (int i = 0; i < count; ++i) {
        const double t = 2.0 + i / scene.camera.fps;
        const sim::CellTruth truth = cell.truthAt(t);
        const sim::ObjectTruth* target = truth.find(scene.defaults.trackTarget);
        if (!target) {
            problem = "no track target in paper-tracking";
            return {};
        }
        // Straight down over the target, at the tracking standoff.
        Pose camera = scene.robot.initialToolInBase;
        camera.translation() =
            target->poseInBase.translation() + Eigen::Vector3d(0, 0, kStandoffMm);
        std::vector<Pose> poses;
        for (const auto& o : truth.objects) poses.push_back(o.poseInBase);
        Frame frame;
        renderer.render(camera, poses, 100 + static_cast<std::uint64_t>(i), true, frame);
        TruthFrame f;
        f.left = frame.left.clone();
        f.right = frame.right.clone();
        const cv::Mat& depth = renderer.trueDepth();
        f.disparity = cv::Mat(depth.size(), CV_32F, cv::Scalar(0));
        for (int v = 0; v < depth.rows; ++v)
            for (int u = 0; u < depth.cols; ++u) {
                const float z = depth.at<float>(v, u);
                if (z > 0.0f) f.disparity.at<float>(v, u) = static_cast<float>(fb / z);
            }
        clearOccluded(f.disparity);
        // The target's outline (its box's corners) in the image, and its depth's band.
        const Pose inCamera = camera.inverse() * target->poseInBase;
        const Eigen::Vector3d half = 0.5 * target->sizeMm;
        double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
        for (int c = 0; c < 8; ++c) {
            const Eigen::Vector3d corner((c & 1) ? half.x() : -half.x(),
                                         (c & 2) ? half.y() : -half.y(),
                                         (c & 4) ? 0.0 : -target->sizeMm.z());
            const Eigen::Vector3d p = inCamera * corner;
            u0 = std::min(u0, k.fx * p.x() / p.z() + k.cx);
            u1 = std::max(u1, k.fx * p.x() / p.z() + k.cx);
            v0 = std::min(v0, k.fy * p.y() / p.z() + k.cy);
            v1 = std::max(v1, k.fy * p.y() / p.z() + k.cy);
        }
        f.focus.region = cv::Rect(cv::Point(static_cast<int>(u0) - kRegionMarginPx,
                                            static_cast<int>(v0) - kRegionMarginPx),
                                  cv::Point(static_cast<int>(u1) + kRegionMarginPx,
                                            static_cast<int>(v1) + kRegionMarginPx)) &
                         cv::Rect(0, 0, k.width, k.height);
        const double dTarget = fb / inCamera.translation().z();
        f.focus.minDisparity = static_cast<int>(std::floor(dTarget)) - kBandPx;
        f.focus.maxDisparity = static_cast<int>(std::ceil(dTarget)) + kBandPx;
        out.push_back(std::move(f));
    }
    return out;
}

// The pixels the focus claims: inside its region, with a true disparity inside its band.
cv::Mat focusMask(const TruthFrame& f) {
    cv::Mat mask(f.disparity.size(), CV_8U, cv::Scalar(0));
    cv::Mat inBand = (f.disparity >= f.focus.minDisparity) & (f.disparity <= f.focus.maxDisparity);
    inBand(f.focus.region).copyTo(mask(f.focus.region));
    return mask;
}

struct Row {
    std::string name;
    double bad1 = 0, bad2 = 0, meanError = 0, matched = 0;  // over the whole frame
    double regionBad1 = 0, regionMatched = 0;               // over the focus pixels
    double medianMs = 0, p95Ms = 0;
};

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
    return v[std::min(rank, v.size() - 1)];
}

// One frame's stereo step, the truth's focus at hand for the focused rows.
using FrameStep = std::function<void(const TruthFrame& frame, StereoResult& out)>;

Row runRow(const std::string& name, const FrameStep& step, const std::vector<TruthFrame>& frames) {
    Row row;
    row.name = name;
    std::vector<double> ms;
    long judged = 0, regionJudged = 0;
    double bad1 = 0, bad2 = 0, err = 0, regionBad = 0;
    long matched = 0, regionMatched = 0;
    StereoResult r;
    for (const TruthFrame& f : frames) {
        step(f, r);
        ms.push_back(r.timing.totalMs());
        const DisparityFigures all = evaluateDisparity(r.disparity, r.valid, f.disparity);
        const DisparityFigures in =
            evaluateDisparity(r.disparity, r.valid, f.disparity, focusMask(f));
        judged += all.judged;
        bad1 += all.bad1 * all.judged;
        bad2 += all.bad2 * all.judged;
        err += all.meanErrorPx * all.matched;
        matched += all.matched;
        regionJudged += in.judged;
        regionBad += in.bad1 * in.judged;
        regionMatched += in.matched;
    }
    row.bad1 = bad1 / std::max(judged, 1L);
    row.bad2 = bad2 / std::max(judged, 1L);
    row.meanError = err / std::max(matched, 1L);
    row.matched = double(matched) / std::max(judged, 1L);
    row.regionBad1 = regionBad / std::max(regionJudged, 1L);
    row.regionMatched = double(regionMatched) / std::max(regionJudged, 1L);
    row.medianMs = percentile(ms, 0.5);
    row.p95Ms = percentile(ms, 0.95);
    return row;
}

// The product's pipeline. `fullFrameScale` 0: the full frame at full quality; otherwise
// focused, the frame at 1/scale.
Row runPipelineRow(const std::string& name, const StereoMatcherSettings& settings,
                   int fullFrameScale, const std::vector<TruthFrame>& frames, const Intrinsics& k) {
    std::shared_ptr<StereoPipeline> pipeline =
        StereoPipeline::create(StereoRectification::alreadyRectified(k), settings).value();
    return runRow(
        name,
        [pipeline, fullFrameScale](const TruthFrame& f, StereoResult& r) {
            if (fullFrameScale > 0)
                pipeline->processFocused(f.left, f.right, f.focus,
                                         FocusedStereoSettings{.fullFrameScale = fullFrameScale},
                                         r);
            else
                pipeline->process(f.left, f.right, r);
        },
        frames);
}

// A stereo step of ContribStereoSteps.h over the whole frame.
Row runContribRow(const std::string& name, const StereoStep& step,
                  const std::vector<TruthFrame>& frames) {
    return runRow(
        name, [&step](const TruthFrame& f, StereoResult& r) { step(f.left, f.right, r); }, frames);
}

}  // namespace

nlohmann::json runStereoRows(const StereoBenchOptions& options, bool& ok) {
    ok = false;
    cv::setNumThreads(options.threads);
    std::string problem;
    const auto frames = renderFrames(options.frames, problem);
    if (frames.empty()) {
        std::fprintf(stderr, "vgr-bench --stereo: %s\n", problem.c_str());
        return {};
    }
    Intrinsics k;
    k.width = 640;
    k.height = 480;
    k.fx = k.fy = 1000.0;
    k.cx = 319.5;
    k.cy = 239.5;
    k.baselineMm = 90.0;
    StereoMatcherSettings base;
    base.numDisparities = 128;
    base.minDisparity = kMinDisparity;
    std::vector<Row> rows;
    const auto with = [&](MatcherAlgorithm a, int block) {
        StereoMatcherSettings s = base;
        s.algorithm = a;
        s.blockSize = block;
        return s;
    };
    rows.push_back(
        runPipelineRow("sgbm (full frame)", with(MatcherAlgorithm::Sgbm, 5), 0, frames, k));
    rows.push_back(
        runPipelineRow("hh (full frame)", with(MatcherAlgorithm::SgbmHH, 5), 0, frames, k));
    rows.push_back(
        runPipelineRow("3way (full frame)", with(MatcherAlgorithm::Sgbm3Way, 5), 0, frames, k));
    rows.push_back(
        runPipelineRow("bm, block 9 (full frame)", with(MatcherAlgorithm::Bm, 9), 0, frames, k));
    // opencv_contrib, judged for issue 15: SGBM with the WLS filter, and the census matchers.
    const StereoRectification rectified = StereoRectification::alreadyRectified(k);
    const StereoMatcherSettings sgbm5 = with(MatcherAlgorithm::Sgbm, 5);
    rows.push_back(runContribRow("sgbm + wls (full frame)",
                                 wlsFilteredSgbmStep(rectified, sgbm5, WlsOptions{}), frames));
    for (const float confidence : {64.0f, 192.0f})
        rows.push_back(runContribRow(
            "sgbm + wls, confidence >= " + std::to_string(static_cast<int>(confidence)),
            wlsFilteredSgbmStep(rectified, sgbm5, WlsOptions{.minConfidence = confidence}),
            frames));
    rows.push_back(runContribRow(
        "3way + wls (full frame)",
        wlsFilteredSgbmStep(rectified, with(MatcherAlgorithm::Sgbm3Way, 5), WlsOptions{}), frames));
    rows.push_back(runContribRow("binary sgbm, census (full frame)",
                                 binarySgbmStep(rectified, sgbm5), frames));
    rows.push_back(runContribRow("binary bm, census 5, window 9 (full frame)",
                                 binaryBmStep(rectified, sgbm5, 9), frames));
    for (const int scale : {2, 4}) {
        const std::string frame = ", frame at 1/" + std::to_string(scale);
        rows.push_back(runPipelineRow("sgbm focused: region + band" + frame,
                                      with(MatcherAlgorithm::Sgbm, 5), scale, frames, k));
        rows.push_back(runPipelineRow("3way focused: region + band" + frame,
                                      with(MatcherAlgorithm::Sgbm3Way, 5), scale, frames, k));
    }

    std::printf(
        "\nstereo: simulated paper scene, 640x480, f 1000 px, baseline 90 mm, camera %.0f "
        "mm above the target; %d frames; disparities %d..%d (128), block 5 unless said; "
        "%d threads.\nJudged: every left pixel the right camera sees with a known truth "
        "(unmatched = bad). Region: the target's outline + %d px, the pixels whose truth "
        "is in its band (target +- %d px).\n",
        kStandoffMm, options.frames, kMinDisparity, kMinDisparity + 127, options.threads,
        kRegionMarginPx, kBandPx);
    std::printf("  %-44s %7s %7s %7s %7s  %9s %8s  %8s %8s  %6s %8s\n", "matcher", "bad>1", "bad>2",
                "err px", "matched", "reg bad>1", "reg mat", "med ms", "p95 ms", "t/sgbm",
                "regbad/sgbm");
    const Row& sgbm = rows.front();
    nlohmann::json out;
    for (const Row& r : rows) {
        std::printf(
            "  %-44s %6.2f%% %6.2f%% %7.3f %6.1f%%  %8.2f%% %7.1f%%  %8.1f %8.1f  %6.3f %8.2f\n",
            r.name.c_str(), 100 * r.bad1, 100 * r.bad2, r.meanError, 100 * r.matched,
            100 * r.regionBad1, 100 * r.regionMatched, r.medianMs, r.p95Ms, r.p95Ms / sgbm.p95Ms,
            sgbm.regionBad1 > 0 ? r.regionBad1 / sgbm.regionBad1 : 0.0);
        out[r.name] = {
            {"bad1", r.bad1},
            {"bad2", r.bad2},
            {"mean_error_px", r.meanError},
            {"matched", r.matched},
            {"region_bad1", r.regionBad1},
            {"region_matched", r.regionMatched},
            {"median_ms", r.medianMs},
            {"p95_ms", r.p95Ms},
            {"p95_over_sgbm", r.p95Ms / sgbm.p95Ms},
            {"region_bad1_over_sgbm", sgbm.regionBad1 > 0 ? r.regionBad1 / sgbm.regionBad1 : 0.0}};
    }
    ok = true;
    return out;
}

}  // namespace vgr::bench
