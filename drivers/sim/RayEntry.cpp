#include "drivers/sim/RayEntry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace vgr::sim {

// Slab test of a ray against an axis-aligned box: true when the ray enters it through a face
// between kNearMm and `before`, with the entry distance and the axis of the face it enters.
bool enterBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
              const Eigen::Vector3d& hi, double before, double& tNear, int& face) {
    tNear = kNearMm;
    double tFar = before;
    face = -1;
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-12) {
            if (origin[k] < lo[k] || origin[k] > hi[k]) return false;
            continue;
        }
        const double inv = 1.0 / d[k];
        double ta = (lo[k] - origin[k]) * inv, tb = (hi[k] - origin[k]) * inv;
        if (ta > tb) std::swap(ta, tb);
        if (ta > tNear) {
            tNear = ta;
            face = k;
        }
        tFar = std::min(tFar, tb);
        if (tNear > tFar) return false;
    }
    return face >= 0 && tNear < before;
}
// A ray against a flat cylinder standing on its axis z (a disc: radius, faces at zLo and zHi):
// true when it enters through the top, the bottom or the side between kNearMm and `before`, with
// the entry distance and the outward normal there (object frame).
bool enterCylinder(const Eigen::Vector3d& origin, const Eigen::Vector3d& d, double radius,
                   double zLo, double zHi, double before, double& tNear, Eigen::Vector3d& normal) {
    // The slab between the faces.
    double tz0 = -std::numeric_limits<double>::max(), tz1 = std::numeric_limits<double>::max();
    if (std::abs(d.z()) < 1e-12) {
        if (origin.z() < zLo || origin.z() > zHi) return false;
    } else {
        tz0 = (zLo - origin.z()) / d.z();
        tz1 = (zHi - origin.z()) / d.z();
        if (tz0 > tz1) std::swap(tz0, tz1);
    }
    // The infinite cylinder: |origin.xy + t d.xy| = radius.
    double tc0 = -std::numeric_limits<double>::max(), tc1 = std::numeric_limits<double>::max();
    const double a = d.x() * d.x() + d.y() * d.y();
    const double b = origin.x() * d.x() + origin.y() * d.y();
    const double c = origin.x() * origin.x() + origin.y() * origin.y() - radius * radius;
    if (a < 1e-18) {
        if (c > 0.0) return false;
    } else {
        const double disc = b * b - a * c;
        if (disc < 0.0) return false;
        const double root = std::sqrt(disc);
        tc0 = (-b - root) / a;
        tc1 = (-b + root) / a;
    }
    const double enter = std::max(tz0, tc0), exit = std::min(tz1, tc1);
    if (!(enter <= exit) || enter < kNearMm || enter >= before) return false;
    tNear = enter;
    if (tz0 >= tc0) {
        normal = Eigen::Vector3d(0.0, 0.0, d.z() > 0.0 ? -1.0 : 1.0);
    } else {
        const Eigen::Vector3d p = origin + enter * d;
        normal = Eigen::Vector3d(p.x(), p.y(), 0.0).normalized();
    }
    return true;
}

// Where a ray enters a plate (box) or a disc, hanging below its top face at z = 0: the entry
// distance and the outward normal (object frame).
bool enterFlatObject(const SceneObject& object, const Eigen::Vector3d& origin,
                     const Eigen::Vector3d& d, double before, double& tNear,
                     Eigen::Vector3d& normal) {
    const Eigen::Vector3d& size = object.sizeMm;
    if (object.shape == ObjectShape::Disc)
        return enterCylinder(origin, d, 0.5 * size.x(), -size.z(), 0.0, before, tNear, normal);
    const Eigen::Vector3d lo(-0.5 * size.x(), -0.5 * size.y(), -size.z());
    const Eigen::Vector3d hi(0.5 * size.x(), 0.5 * size.y(), 0.0);
    int face = -1;
    if (!enterBox(origin, d, lo, hi, before, tNear, face)) return false;
    normal = Eigen::Vector3d::Zero();
    normal[face] = d[face] > 0.0 ? -1.0 : 1.0;
    return true;
}

}  // namespace vgr::sim
