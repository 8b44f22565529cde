#pragma once
// Contour following (the paper's section 4.2) as guidance for the pose servo. The path is the
// vertical plane through the picked start and end points. While approaching, the servo is given
// a virtual target at the start point, oriented along the path, so the camera ends up over it,
// orthogonal to the surface and aligned with the path. While running, the surface under the
// image centre is the target: depth and slant come from it, the cross-track error from its
// distance to the path plane, and the motion along the path is a constant-speed feed-forward
// along the surface tangent. Pure; no allocation.

#include "core/geometry/Pose.h"
#include "core/runtime/TrackingStage.h"

namespace vgr {

struct ContourGuidance {
    Pose targetInCamera = Pose::Identity();  // for the servo, at the observation's image time
    Eigen::Vector3d alongPathVelocity = Eigen::Vector3d::Zero();  // base frame, mm/s
    double crossTrackMm = 0.0;  // signed distance of the centre point from the path plane
    double progressMm = 0.0;    // along the path from the start, plan view
    double lengthMm = 0.0;
    bool reachedEnd = false;
};

class ContourGuide {
  public:
    void start(const ContourPath& path, double speedMmS);
    const ContourPath& path() const { return path_; }
    double lengthMm() const;

    // Approach: the start point as a virtual target, seen from `cameraInBase`.
    ContourGuidance approach(const Pose& cameraInBase) const;
    // Running: `surfaceInCamera` is the surface frame under the image centre (z = normal),
    // measured from `cameraInBaseAtImage`.
    ContourGuidance follow(const Pose& surfaceInCamera, const Pose& cameraInBaseAtImage) const;

  private:
    Eigen::Vector3d planDirection() const;  // unit, horizontal, start to end
    Pose surfaceFrame(const Eigen::Vector3d& originInBase,
                      const Eigen::Vector3d& normalInBase) const;

    ContourPath path_;
    double speedMmS_ = 0.0;
};

}  // namespace vgr
