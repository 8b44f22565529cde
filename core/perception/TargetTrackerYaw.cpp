// TargetTracker, the yaw by the outline's symmetry: an elongated outline's from its major axis
// (modulo 180 degrees), a square's from its sides' directions (modulo 90, SquareOutline), a
// disc's not at all; and its advance between frames by the camera's turn and the yaw rate.

#include "core/perception/TargetTracker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vgr {

double TargetTracker::continuousYaw(double axisRad) const {
    if (!haveYaw_) return wrapAngle(axisRad);
    // An axis has no sign, and a square's four sides look alike: of the turns of the axis by the
    // outline's period, the one nearest the last yaw.
    const double period =
        outline_ == OutlineSymmetry::QuarterTurn ? std::numbers::pi / 2 : std::numbers::pi;
    return wrapAngle(lastYawRad_ + std::remainder(axisRad - lastYawRad_, period));
}

TargetTracker::OutlineYaw TargetTracker::measureOutlineYaw(const Blob& blob, double areaRatio) {
    const TrustThresholds& t = config_.trust;
    OutlineYaw r;
    r.yawRad = haveYaw_ ? lastYawRad_ : blob.majorAxisRad;
    // A partly hidden outline's shape is not the target's (half a square is a rectangle): the
    // symmetry is learnt from whole views only, and the yaw trusted only from them.
    const bool whole = areaRatio >= t.minVisibleForYaw;
    double sideRad = blob.majorAxisRad;
    if (blob.elongation() >= t.minElongationForYaw) {
        r.symmetry = OutlineSymmetry::HalfTurn;
    } else if (const auto square = squareOutline_.measure(blobAnalyzer_.labels(), blob)) {
        r.symmetry = square->rectangleFill >= t.minRectangleFillForYaw
                         ? OutlineSymmetry::QuarterTurn
                         : OutlineSymmetry::Round;
        sideRad = square->sideDirectionRad;
    }
    if (whole && r.symmetry != OutlineSymmetry::Unknown) outline_ = r.symmetry;
    r.trusted = whole && (r.symmetry == OutlineSymmetry::HalfTurn ||
                          r.symmetry == OutlineSymmetry::QuarterTurn);
    if (r.trusted) r.yawRad = continuousYaw(sideRad);
    return r;
}

void TargetTracker::advanceYaw(double timeS, const Pose* cameraMotion) {
    stepDtS_ = std::clamp(timeS - stepTimeS_, 0.0, 1.0);
    stepTimeS_ = timeS;
    if (!haveYaw_) return;
    if (cameraMotion != nullptr && isFinite(*cameraMotion)) {
        // The camera turned under the target: its image axis turns the other way.
        const Eigen::Vector3d axis =
            cameraMotion->linear().transpose() *
            Eigen::Vector3d(std::cos(lastYawRad_), std::sin(lastYawRad_), 0.0);
        if (axis.head<2>().norm() > 1e-6) {
            const double turned = std::atan2(axis.y(), axis.x());
            yawFit_.cameraTurned(wrapAngle(turned - lastYawRad_));
            lastYawRad_ = turned;
        }
    }
    lastYawRad_ = wrapAngle(lastYawRad_ + yawRateRadS_ * stepDtS_);
}

}  // namespace vgr
