// vgr-bench: the per-frame perception step, on the simulated paper scene at the tracking
// standoff and three resolutions, against the memory floor and against what users of OpenCV or
// PCL would write for the same segmentation. The exit code checks that every method followed the
// clicked target, that alternatives of a stage agree, and one ratio of times that load hardly
// moves: perception's fast end (p10) grows no faster than the pixel count. No absolute time is
// checked (README.md, "Benchmark").

#include "core/perception/TargetTracker.h"

#include "tests/bench/BenchFrames.h"
#include "tests/bench/BenchRows.h"
#include "tests/bench/PcdRows.h"
#include "tests/bench/PeerSegmentation.h"
#include "tests/bench/StageRows.h"
#include "tests/bench/StereoRows.h"
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <pcl/console/print.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

using namespace vgr;
using namespace vgr::bench;

namespace {

constexpr double kStandoffMm = 600.0;  // the tracking standoff (ControlSettings' default)
constexpr double kReplayStartS = 1.0;  // from here the target is clear of its neighbours
constexpr char kTarget[] = "target";

struct Options {
    std::string jsonPath;
    int steps = 200;         // timed steps per row
    int euclideanSteps = 5;  // EuclideanClusterExtraction takes about a second a frame
    int frames = 16;         // replayed frames per resolution
    int stageRepetitions = 300;
    bool stagesOnly = false;  // only the stage rows: for repeated runs of them
};

volatile double floorSink = 0.0;  // keeps the floor's reads from being optimised away

// The fastest honest read of a frame: every z, with eight independent sums so that the loop is
// bound by memory, not by the latency of one chain of float additions.
float sumOfZ(const cv::Mat& cloud) {
    float acc[8] = {};
    for (int r = 0; r < cloud.rows; ++r) {
        const float* p = cloud.ptr<float>(r);
        int c = 0;
        for (; c + 8 <= cloud.cols; c += 8)
            for (int k = 0; k < 8; ++k) acc[k] += p[3 * (c + k) + 2];
        for (; c < cloud.cols; ++c) acc[0] += p[3 * c + 2];
    }
    float s = 0.0f;
    for (float a : acc) s += a;
    return s;
}

struct ResolutionRun {
    BenchFrames frames;
    std::vector<MethodRow> rows;
    StageRows stages;
    double bandCentreMm = 0.0;
    bool selected = false;
    std::string selectionProblem;
    const MethodRow* row(const std::string& name) const {
        for (const MethodRow& r : rows)
            if (r.name == name) return &r;
        return nullptr;
    }
};

ReplayedMethod perceptionMethod(const BenchFrames& f, TargetTracker& tracker, int steps) {
    ReplayedMethod m;
    m.row.name = "perception";
    m.row.what = "the full step: band-pass, blobs, holes, association, plane fit, filter";
    m.steps = steps;
    m.select = [&f, &tracker] {
        return tracker.select(*f.frames.front().frame, f.click).status == TargetStatus::Locked;
    };
    m.step = [&f, &tracker](std::size_t i) {
        const TargetObservation o = tracker.update(*f.frames[i].frame);
        StepOutcome out;
        out.fullJob = o.status == TargetStatus::Locked;
        if (out.fullJob) out.positionMm = o.pose.translation();
        return out;
    };
    return m;
}

ReplayedMethod floorMethod(const BenchFrames& f, int steps, bool openCvSum) {
    ReplayedMethod m;
    m.row.name = openCvSum ? "floor: cv::sum" : "floor: sum of z";
    m.row.what = openCvSum ? "cv::sum of the cloud (SIMD), every float" : "every z, 8 accumulators";
    m.steps = steps;
    m.select = [] { return true; };
    m.step = [&f, openCvSum](std::size_t i) {
        const cv::Mat& cloud = f.frames[i].frame->cloud;
        floorSink = openCvSum ? cv::sum(cloud)[2] : sumOfZ(cloud);
        return StepOutcome{true, std::nullopt};
    };
    return m;
}

ReplayedMethod peerMethod(const BenchFrames& f, SegmentationPeer& peer, const std::string& what,
                          int steps) {
    ReplayedMethod m;
    m.row.name = peer.name();
    m.row.what = what;
    m.steps = steps;
    m.select = [&f, &peer] { return peer.select(0, *f.frames.front().frame, f.click).has_value(); };
    m.step = [&f, &peer](std::size_t i) {
        const auto p = peer.update(i, *f.frames[i].frame);
        return StepOutcome{p.has_value(), p};
    };
    return m;
}

ResolutionRun runResolution(const Resolution& res, const Options& o) {
    ResolutionRun run;
    auto frames = renderBenchFrames(res, kStandoffMm, kReplayStartS, o.frames);
    if (!frames) {
        run.selectionProblem = frames.error();
        return run;
    }
    run.frames = std::move(frames.value());
    const BenchFrames& f = run.frames;
    const PerceptionConfig config;
    TargetTracker tracker(config);
    {
        const TargetObservation s = tracker.select(*f.frames.front().frame, f.click);
        run.selected = s.status == TargetStatus::Locked;
        if (!run.selected) run.selectionProblem = "selection failed: " + s.reason;
        run.bandCentreMm = s.heightMm;
    }
    if (!run.selected) return run;

    if (!o.stagesOnly) {
        std::vector<const Frame*> raw;
        for (const BenchFrame& b : f.frames) raw.push_back(b.frame.get());
        const auto clouds = toPclClouds(raw, config.zMaxMm);
        BlobAnalyzerPeer ours(config);
        OpenCvPeer opencv(config);
        PclPeer organized(config, PclPeer::Clustering::Organized, clouds);
        PclPeer euclidean(config, PclPeer::Clustering::EuclideanKdTree, clouds);
        std::vector<ReplayedMethod> methods;
        methods.push_back(perceptionMethod(f, tracker, o.steps));
        methods.push_back(floorMethod(f, o.steps, false));
        methods.push_back(floorMethod(f, o.steps, true));
        methods.push_back(peerMethod(
            f, ours, "ours cut to the peers' work: band, BlobAnalyzer, window, association",
            o.steps));
        methods.push_back(peerMethod(
            f, opencv, "band, holes + connectedComponentsWithStats (4-conn.), window, association",
            o.steps));
        methods.push_back(peerMethod(f, organized,
                                     "PassThrough + OrganizedConnectedComponentSegmentation "
                                     "(3 mm), holes, window, association",
                                     o.steps));
        methods.push_back(peerMethod(f, euclidean,
                                     "PassThrough + EuclideanClusterExtraction (3 mm), holes, "
                                     "window, association: one thing a PCL user might write",
                                     o.euclideanSteps));
        replayInTurn(f, methods, kTarget);
        for (ReplayedMethod& m : methods) {
            if (m.selectionFailed && m.row.steps == 0)
                run.selectionProblem += m.row.name + " found no target at the click; ";
            m.row.withoutPosition = m.row.name.rfind("floor", 0) == 0 ? 0 : m.row.withoutPosition;
            run.rows.push_back(std::move(m.row));
        }
    }
    addBandPassRows(f, run.bandCentreMm, config.bandHalfWidthMm, config.zMaxMm, o.stageRepetitions,
                    run.stages);
    addMedianRows(f, run.bandCentreMm, config.bandHalfWidthMm, config.zMaxMm,
                  10 * o.stageRepetitions, run.stages);
    if (res.width == 640) addPcdReadRows(f, 20, run.stages);  // the recordings' resolution
    return run;
}

void printSummary(const char* name, const std::optional<TimingSummary>& s, const std::string& extra,
                  const std::string& what) {
    if (s)
        std::printf("  %-36s %5d %9.4f %9.4f %9.4f %9.4f  %-10s %s\n", name, s->samples, s->p10Ms,
                    s->medianMs, s->meanMs, s->p99Ms, extra.c_str(), what.c_str());
    else
        std::printf("  %-36s %5d %9s %9s %9s %9s  %-10s %s\n", name, 0, "-", "-", "-", "-",
                    extra.c_str(), what.c_str());
}

void printRun(const ResolutionRun& run) {
    const BenchFrames& f = run.frames;
    std::printf(
        "\n%s, standoff %.0f mm, %zu frames (%.1f MB of cloud), band %.1f +- 30 mm, one thread\n",
        f.resolution.name().c_str(), f.standoffMm, f.frames.size(), f.cloudBytes() / 1e6,
        run.bandCentreMm);
    std::printf("  %-36s %5s %9s %9s %9s %9s  %-10s %s\n", "row (ms)", "n", "p10", "median", "mean",
                "p99", "on target", "what");
    for (const MethodRow& r : run.rows) {
        const bool floor = r.name.rfind("floor", 0) == 0;
        const std::string onTarget =
            floor ? "" : std::to_string(r.onTarget) + "/" + std::to_string(r.steps);
        printSummary(r.name.c_str(), r.fullJob.summary(), onTarget, r.what);
        if (r.otherSteps.count() > 0)
            printSummary(("  " + r.name + ", other steps").c_str(), r.otherSteps.summary(), "",
                         "steps without a measured target (occluded, lost): less work");
    }
    for (const StageRow& s : run.stages.rows)
        printSummary(("  " + s.name).c_str(), s.ms.summary(), "", s.what);
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    bool stereoOnly = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--json" && i + 1 < argc)
            o.jsonPath = argv[++i];
        else if (a == "--steps" && i + 1 < argc)
            o.steps = std::max(10, std::atoi(argv[++i]));
        else if (a == "--stages-only")
            o.stagesOnly = true;
        else if (a == "--stereo")
            stereoOnly = true;
        else {
            std::fprintf(stderr,
                         "usage: vgr-bench [--json FILE] [--steps N] [--stages-only] [--stereo]\n");
            return a == "--help" ? 0 : 2;
        }
    }
    if (stereoOnly) {
        // The stereo table alone: the matchers on the simulator's truth (StereoRows.h).
        bool ok = false;
        const nlohmann::json j = runStereoRows({}, ok);
        if (ok && !o.jsonPath.empty()) std::ofstream(o.jsonPath) << j.dump(2) << "\n";
        return ok ? 0 : 1;
    }
    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);  // PassThrough warns on every call
    cv::setNumThreads(1);

    const std::vector<Resolution> resolutions{
        {320, 240, 500.0}, {640, 480, 1000.0}, {1280, 960, 2000.0}};
    std::vector<ResolutionRun> runs;
    std::printf(
        "vgr-bench: simulated paper scene; every row replays the same frames in the same order;\n"
        "a step is timed from frame 1 to N-1, then the method selects again on frame 0 (not "
        "timed).\n"
        "The floor bounds from below any step that reads every point of each frame once.\n");
    for (const Resolution& r : resolutions) {
        runs.push_back(runResolution(r, o));
        if (!runs.back().selected) {
            std::fprintf(stderr, "vgr-bench: %s: %s\n", r.name().c_str(),
                         runs.back().selectionProblem.c_str());
            return 1;
        }
        printRun(runs.back());
    }

    // Checks: identity and agreement, and one ratio of times (see the top of the file).
    std::vector<std::string> failures;
    for (const ResolutionRun& run : runs) {
        const std::string where = run.frames.resolution.name() + ": ";
        for (const MethodRow& r : run.rows) {
            if (r.name.rfind("floor", 0) == 0) continue;
            if (r.offTarget > 0)
                failures.push_back(where + r.name + " followed another object in " +
                                   std::to_string(r.offTarget) + " steps");
            if (r.onTarget < r.steps)
                failures.push_back(where + r.name + " measured the target in " +
                                   std::to_string(r.onTarget) + " of " + std::to_string(r.steps) +
                                   " steps");
        }
        for (const std::string& d : run.stages.differences) failures.push_back(where + d);
        if (!run.selectionProblem.empty()) failures.push_back(where + run.selectionProblem);
    }
    // Perception grows no faster than the pixel count (4x per resolution step), on the fast end
    // of its steps (p10), which the machine's other load touches least.
    for (std::size_t k = 1; k < runs.size(); ++k) {
        const MethodRow* lo = runs[k - 1].row("perception");
        const MethodRow* hi = runs[k].row("perception");
        if (lo == nullptr || hi == nullptr) continue;
        const auto a = lo->fullJob.summary(), b = hi->fullJob.summary();
        const double pixels =
            static_cast<double>(runs[k].frames.frames.front().frame->cloud.total()) /
            static_cast<double>(runs[k - 1].frames.frames.front().frame->cloud.total());
        if (a && b && b->p10Ms > pixels * a->p10Ms)
            failures.push_back("perception (p10) grows faster than the pixel count from " +
                               runs[k - 1].frames.resolution.name() + " to " +
                               runs[k].frames.resolution.name());
    }
    std::printf("\nchecks: %s\n",
                failures.empty() ? "every method followed the clicked target in every timed step; "
                                   "perception (p10) grows no faster than the pixel count; each "
                                   "stage's alternatives give the same result"
                                 : "FAILED");
    for (const std::string& s : failures) std::printf("  %s\n", s.c_str());

    if (!o.jsonPath.empty()) {
        nlohmann::json j;
        for (const ResolutionRun& run : runs) {
            nlohmann::json r;
            r["standoff_mm"] = run.frames.standoffMm;
            r["frames"] = run.frames.frames.size();
            r["cloud_bytes"] = run.frames.cloudBytes();
            for (const MethodRow& m : run.rows) r["rows"][m.name] = m.toJson();
            r["stages"] = run.stages.toJson();
            j["resolutions"][run.frames.resolution.name()] = r;
        }
        j["checks_failed"] = failures;
        std::ofstream out(o.jsonPath);
        if (!out) {
            std::fprintf(stderr, "vgr-bench: cannot write %s\n", o.jsonPath.c_str());
            return 1;
        }
        out << j.dump(2) << "\n";
    }
    return failures.empty() ? 0 : 3;
}
