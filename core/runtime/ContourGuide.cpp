#include "core/runtime/ContourGuide.h"

namespace vgr {

void ContourGuide::start(const ContourPath& path, double speedMmS) {
    path_ = path;
    speedMmS_ = speedMmS;
}

Eigen::Vector3d ContourGuide::planDirection() const {
    Eigen::Vector3d d = path_.endMm - path_.startMm;
    d.z() = 0.0;
    const double n = d.norm();
    return n > 1e-9 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::UnitX();
}

double ContourGuide::lengthMm() const {
    Eigen::Vector3d d = path_.endMm - path_.startMm;
    d.z() = 0.0;
    return d.norm();
}

Pose ContourGuide::surfaceFrame(const Eigen::Vector3d& originInBase,
                                const Eigen::Vector3d& normalInBase) const {
    // z along the normal, x along the path direction laid on the surface.
    const Eigen::Vector3d z = normalInBase.normalized();
    Eigen::Vector3d x = planDirection();
    x = (x - z * z.dot(x)).normalized();
    Pose p = Pose::Identity();
    p.linear().col(0) = x;
    p.linear().col(1) = z.cross(x);
    p.linear().col(2) = z;
    p.translation() = originInBase;
    return p;
}

ContourGuidance ContourGuide::approach(const Pose& cameraInBase) const {
    ContourGuidance g;
    g.lengthMm = lengthMm();
    g.targetInCamera = cameraInBase.inverse() * surfaceFrame(path_.startMm, path_.startNormal);
    return g;
}

ContourGuidance ContourGuide::follow(const Pose& surfaceInCamera,
                                     const Pose& cameraInBaseAtImage) const {
    ContourGuidance g;
    g.lengthMm = lengthMm();
    const Pose surfaceInBase = cameraInBaseAtImage * surfaceInCamera;
    const Eigen::Vector3d q = surfaceInBase.translation();
    Eigen::Vector3d n = surfaceInBase.linear().col(2);
    if (n.z() < 0.0) n = -n;  // away from the surface, upward
    const Eigen::Vector3d d = planDirection();
    const Eigen::Vector3d side = d.cross(Eigen::Vector3d::UnitZ()).normalized();
    g.crossTrackMm = (q - path_.startMm).dot(side);
    g.progressMm = (q - path_.startMm).dot(d);
    g.reachedEnd = g.progressMm >= g.lengthMm;
    // The virtual target sits on the path plane beside the measured point: the servo removes the
    // cross-track error and leaves the along-path position to the feed-forward.
    const Pose target = surfaceFrame(q - side * g.crossTrackMm, n);
    g.targetInCamera = cameraInBaseAtImage.inverse() * target;
    g.alongPathVelocity = g.reachedEnd ? Eigen::Vector3d::Zero()
                                       : Eigen::Vector3d(target.linear().col(0) * speedMmS_);
    return g;
}

}  // namespace vgr
