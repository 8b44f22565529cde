#pragma once
// The frames the benchmark replays: consecutive frames of the simulated paper scene, with the
// camera held still at the tracking standoff above the target, at a chosen resolution (the
// scene's camera, as its JSON would set it: width, height, focal length). Each frame keeps the
// ground truth of every object, in the camera frame, to tell which object a method tracked.

#include "core/camera/Frame.h"
#include "core/common/Status.h"

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include <memory>
#include <string>
#include <vector>

namespace vgr::bench {

struct Resolution {
    int width = 640;
    int height = 480;
    double focalPx = 1000.0;
    std::string name() const;
};

struct ObjectInCamera {
    std::string name;
    Eigen::Vector3d topCentreMm;  // camera frame
};

struct BenchFrame {
    std::shared_ptr<const Frame> frame;
    std::vector<ObjectInCamera> truth;
};

struct BenchFrames {
    Resolution resolution;
    double standoffMm = 0.0;  // the camera's height above the target's top face
    std::vector<BenchFrame> frames;
    cv::Point2i click;  // the target's true centre in frames[0]
    std::size_t cloudBytes() const;
};

// `count` frames at the camera's rate from `startS`, the camera `standoffMm` above the
// target's top face and centred on where the target is halfway through them.
Result<BenchFrames> renderBenchFrames(const Resolution& resolution, double standoffMm,
                                      double startS, int count);

// The object whose top centre is nearest `positionMm` (camera frame), if within `withinMm`;
// "none" otherwise.
std::string identify(const BenchFrame& frame, const Eigen::Vector3d& positionMm, double withinMm);

}  // namespace vgr::bench
