#include "tests/bench/BenchFrames.h"

#include "drivers/sim/Scene.h"
#include "drivers/sim/SimCell.h"

#include <cmath>
#include <limits>

namespace vgr::bench {

std::string Resolution::name() const {
    return std::to_string(width) + "x" + std::to_string(height) + " f" +
           std::to_string(static_cast<int>(std::lround(focalPx)));
}

std::size_t BenchFrames::cloudBytes() const {
    std::size_t bytes = 0;
    for (const BenchFrame& f : frames) bytes += f.frame->cloud.total() * f.frame->cloud.elemSize();
    return bytes;
}

Result<BenchFrames> renderBenchFrames(const Resolution& resolution, double standoffMm,
                                      double startS, int count) {
    auto loaded = sim::loadBuiltinScene("paper-tracking");
    if (!loaded) return Result<BenchFrames>::failure(loaded.error());
    sim::Scene scene = loaded.value();
    scene.camera.width = resolution.width;
    scene.camera.height = resolution.height;
    scene.camera.focalPx = resolution.focalPx;

    // Where the target is halfway through the replay, from a cell that is not rendered.
    const double midS = startS + 0.5 * count / scene.camera.fps;
    Eigen::Vector3d targetMid;
    {
        sim::SimCell probe(scene, 1);
        const sim::ObjectTruth* t = probe.truthAt(midS).find(scene.defaults.trackTarget);
        if (t == nullptr)
            return Result<BenchFrames>::failure("paper-tracking: no track target in the scene");
        targetMid = t->poseInBase.translation();
    }
    // The camera looks straight down (the scene's own orientation), standoff above the target.
    scene.robot.initialToolInBase.translation() =
        Eigen::Vector3d(targetMid.x(), targetMid.y(), targetMid.z() + standoffMm);

    sim::SimCell cell(scene, 1);
    if (Status s = cell.camera()->start(); !s) return Result<BenchFrames>::failure(s.message());
    BenchFrames out;
    out.resolution = resolution;
    out.standoffMm = standoffMm;
    cell.advanceTo(startS);
    for (double t = startS; static_cast<int>(out.frames.size()) < count;
         t += 1.0 / scene.camera.fps) {
        for (auto& f : cell.advanceTo(t)) {
            const auto truth = cell.truthOfFrame(f->sequence);
            if (!truth)
                return Result<BenchFrames>::failure("no truth for frame " +
                                                    std::to_string(f->sequence));
            BenchFrame b;
            b.frame = f;
            const Pose baseInCamera = truth->cameraInBase.inverse();
            for (const sim::ObjectTruth& o : truth->objects)
                b.truth.push_back({o.name, baseInCamera * o.poseInBase.translation()});
            out.frames.push_back(std::move(b));
            if (static_cast<int>(out.frames.size()) == count) break;
        }
    }
    const Intrinsics k = cell.camera()->intrinsics();
    for (const ObjectInCamera& o : out.frames.front().truth)
        if (o.name == scene.defaults.trackTarget)
            out.click = cv::Point2i(
                static_cast<int>(std::lround(k.fx * o.topCentreMm.x() / o.topCentreMm.z() + k.cx)),
                static_cast<int>(std::lround(k.fy * o.topCentreMm.y() / o.topCentreMm.z() + k.cy)));
    return out;
}

std::string identify(const BenchFrame& frame, const Eigen::Vector3d& positionMm, double withinMm) {
    std::string best = "none";
    double bestMm = withinMm;
    for (const ObjectInCamera& o : frame.truth) {
        const double d = (o.topCentreMm - positionMm).norm();
        if (d <= bestMm) {
            bestMm = d;
            best = o.name;
        }
    }
    return best;
}

}  // namespace vgr::bench
