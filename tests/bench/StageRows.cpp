#include "tests/bench/StageRows.h"

#include "core/perception/CloudPreprocessor.h"

#include "tests/bench/BandPassAlternatives.h"
#include "tests/bench/HistogramSelector.h"
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

namespace vgr::bench {

nlohmann::json StageRows::toJson() const {
    nlohmann::json j;
    for (const StageRow& r : rows)
        j[r.name] = {{"what", r.what}, {"ms", vgr::bench::toJson(r.ms.summary())}};
    j["same_results"] = sameResults;
    j["differences"] = differences;
    return j;
}

namespace {

std::vector<cv::Mat> noisyCopies(const BenchFrames& frames, int count) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<cv::Mat> out;
    for (int k = 0; k < count; ++k) {
        cv::Mat cloud = frames.frames[1 + static_cast<std::size_t>(k) % (frames.frames.size() - 1)]
                            .frame->cloud.clone();
        for (int r = 0; r < cloud.rows; ++r)
            for (auto* p = cloud.ptr<cv::Vec3f>(r); p != cloud.ptr<cv::Vec3f>(r) + cloud.cols;
                 ++p) {
                const float x = u(rng);
                if (x < 0.30f)
                    *p = cv::Vec3f(0.0f, 0.0f, 0.0f);
                else if (x < 0.31f)
                    (*p)[0] = std::numeric_limits<float>::quiet_NaN();
            }
        out.push_back(cloud);
    }
    return out;
}

}  // namespace

void addBandPassRows(const BenchFrames& frames, double bandCentreMm, double halfWidthMm,
                     double zMaxMm, int repetitions, StageRows& out) {
    std::vector<const cv::Mat*> clean;
    for (std::size_t i = 1; i < frames.frames.size(); ++i)
        clean.push_back(&frames.frames[i].frame->cloud);
    const std::vector<cv::Mat> noisy = noisyCopies(frames, 4);
    std::vector<const cv::Mat*> noisyPtrs;
    for (const cv::Mat& m : noisy) noisyPtrs.push_back(&m);

    cv::Mat ours, other, zOnly;
    using Variant = std::function<void(const cv::Mat&, cv::Mat&)>;
    struct Candidate {
        std::string name, what;
        Variant run;
        bool sameMask;  // gives the step's mask (the z-only one does not reject NaN x, y)
    };
    const std::vector<Candidate> candidates{
        {"band-pass (step)", "as in the step: z in band, then x, y finite (hand-written)",
         [&](const cv::Mat& c, cv::Mat& m) {
             bandPassMask(c, zMaxMm, bandCentreMm, halfWidthMm, m);
         },
         true},
        {"band-pass (cv::inRange x, y, z)", "one inRange on the 3 channels: finite x, y; z in band",
         [&](const cv::Mat& c, cv::Mat& m) {
             inRangeBandPass(c, zMaxMm, bandCentreMm, halfWidthMm, m);
         },
         true},
        {"band-pass (z only)", "extractChannel + inRange on z: does not reject NaN x, y",
         [&](const cv::Mat& c, cv::Mat& m) {
             cv::extractChannel(c, zOnly, 2);
             cv::inRange(zOnly, std::max(bandCentreMm - halfWidthMm, 1e-6),
                         std::min(bandCentreMm + halfWidthMm, zMaxMm), m);
         },
         false}};
    for (const auto& [set, label] :
         {std::pair{&clean, std::string("")}, std::pair{&noisyPtrs, std::string(", noisy")}}) {
        std::vector<StageRow> rows;
        for (const Candidate& c : candidates) rows.push_back({c.name + label, c.what, {}});
        // In turn, one pass over the frames each, so that each variant meets the same cache
        // (it reads frames the others read a pass ago) and the same load.
        for (int done = 0; done < repetitions;) {
            const int pass = std::min(static_cast<int>(set->size()), repetitions - done);
            for (std::size_t v = 0; v < candidates.size(); ++v)
                for (int k = 0; k < pass; ++k) {
                    const cv::Mat& cloud = *(*set)[static_cast<std::size_t>(k)];
                    rows[v].ms.add(timeMs([&] { candidates[v].run(cloud, other); }));
                }
            done += pass;
        }
        for (const cv::Mat* cloud : *set) {
            bandPassMask(*cloud, zMaxMm, bandCentreMm, halfWidthMm, ours);
            for (std::size_t v = 1; v < candidates.size(); ++v) {
                if (!candidates[v].sameMask) continue;
                candidates[v].run(*cloud, other);
                if (cv::countNonZero(ours != other) != 0) {
                    out.sameResults = false;
                    out.differences.push_back(rows[v].name + ": mask differs from the step's");
                }
            }
        }
        for (StageRow& r : rows) out.rows.push_back(std::move(r));
    }
}

void addMedianRows(const BenchFrames& frames, double bandCentreMm, double halfWidthMm,
                   double zMaxMm, int repetitions, StageRows& out) {
    // The target's points: in the band, around the click.
    const cv::Mat& cloud = frames.frames.front().frame->cloud;
    cv::Mat band;
    bandPassMask(cloud, zMaxMm, bandCentreMm, halfWidthMm, band);
    std::vector<float> z;
    const int reach = cloud.cols / 8;  // the target spans about a sixth of the image
    for (int r = std::max(frames.click.y - reach, 0);
         r < std::min(frames.click.y + reach, cloud.rows); ++r)
        for (int c = std::max(frames.click.x - reach, 0);
             c < std::min(frames.click.x + reach, cloud.cols); ++c)
            if (band.at<std::uint8_t>(r, c) != 0) z.push_back(cloud.at<cv::Vec3f>(r, c)[2]);
    if (z.size() < 2500) {
        out.sameResults = false;
        out.differences.push_back("plane-fit median: only " + std::to_string(z.size()) +
                                  " target points near the click");
        return;
    }
    double mean = 0.0;
    for (float v : z) mean += v;
    mean /= static_cast<double>(z.size());
    HistogramSelector histogram;
    std::vector<float> scratch;
    for (std::size_t count : {std::size_t(500), std::size_t(2500)}) {
        // Evenly spread over the target, as the plane fit subsamples.
        std::vector<float> distances;
        for (std::size_t k = 0; k < count; ++k)
            distances.push_back(static_cast<float>(std::abs(z[k * z.size() / count] - mean)));
        const std::string n = std::to_string(count);
        StageRow nth{"plane-fit median, " + n, "as in the step: copy + std::nth_element", {}};
        StageRow hist{"plane-fit median, " + n + " (histogram)", "the selection it replaced", {}};
        float a = 0.0f, b = 0.0f;
        for (int k = 0; k < repetitions; ++k) {  // alternating, for the same load
            nth.ms.add(timeMs([&] {
                scratch.assign(distances.begin(), distances.end());
                const auto middle = scratch.begin() + static_cast<std::ptrdiff_t>(count / 2);
                std::nth_element(scratch.begin(), middle, scratch.end());
                a = *middle;
            }));
            hist.ms.add(timeMs([&] { b = histogram.kth(distances, count / 2); }));
        }
        if (a != b) {
            out.sameResults = false;
            out.differences.push_back(nth.name + ": the histogram selection gives another value");
        }
        out.rows.push_back(std::move(nth));
        out.rows.push_back(std::move(hist));
    }
}

}  // namespace vgr::bench
