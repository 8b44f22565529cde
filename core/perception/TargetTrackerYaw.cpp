// TargetTracker, the yaw by the outline's symmetry: an elongated outline's from its major axis
// (modulo 180 degrees), a square's from its sides' directions (modulo 90, SquareOutline), a
// disc's not at all.

#include "core/perception/TargetTracker.h"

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

}  // namespace vgr
