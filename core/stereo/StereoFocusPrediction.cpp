#include "core/stereo/StereoFocusPrediction.h"

#include <algorithm>
#include <cmath>

namespace vgr::stereo {

std::optional<StereoFocus> predictFocus(const TargetObservation& o, const Intrinsics& k,
                                        double frameIntervalS,
                                        const FocusPredictionSettings& settings) {
    if (!o.measured() && !(o.status == TargetStatus::Occluded && o.predictionConfident))
        return std::nullopt;
    const auto chosen =
        std::find_if(o.explanation.candidates.begin(), o.explanation.candidates.end(),
                     [](const CandidateExplanation& c) { return c.chosen; });
    const double z = o.pose.translation().z();
    if (chosen == o.explanation.candidates.end() || chosen->bbox.empty() || !(z > 1.0))
        return std::nullopt;
    // The outline moved by one frame of the track's motion, in pixels.
    const Eigen::Vector3d step = o.velocityMmS * frameIntervalS;
    const double du = k.fx * step.x() / z, dv = k.fy * step.y() / z;
    const double grow = settings.marginPx;
    const cv::Rect2d moved(chosen->bbox.x + std::min(du, 0.0) - grow,
                           chosen->bbox.y + std::min(dv, 0.0) - grow,
                           chosen->bbox.width + std::abs(du) + 2 * grow,
                           chosen->bbox.height + std::abs(dv) + 2 * grow);
    StereoFocus focus;
    focus.region = cv::Rect(cv::Point(static_cast<int>(std::floor(moved.x)),
                                      static_cast<int>(std::floor(moved.y))),
                            cv::Point(static_cast<int>(std::ceil(moved.br().x)),
                                      static_cast<int>(std::ceil(moved.br().y)))) &
                   cv::Rect(0, 0, k.width, k.height);
    // The band of depths the target can be at, next frame: as a disparity, f B / z.
    const double zNext = z + step.z();
    const double fb = k.fx * k.baselineMm;
    const double nearMm = std::max(zNext - settings.depthBandMm, 1.0);
    focus.minDisparity = static_cast<int>(std::floor(fb / (zNext + settings.depthBandMm)));
    focus.maxDisparity = static_cast<int>(std::ceil(fb / nearMm));
    if (focus.region.empty()) return std::nullopt;
    return focus;
}

}  // namespace vgr::stereo
