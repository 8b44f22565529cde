#pragma once
// Where a camera ray enters a simulated solid: a box (a plate) or a flat cylinder (a disc), in
// the solid's own frame. Rays start kNearMm in front of the camera, so a solid the camera is in
// is not seen.

#include "drivers/sim/Scene.h"

#include <Eigen/Core>

namespace vgr::sim {

inline constexpr double kNearMm = 1.0;

// Slab test of a ray against an axis-aligned box: true when the ray enters it through a face
// between kNearMm and `before`, with the entry distance and the axis of the face it enters.
bool enterBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
              const Eigen::Vector3d& hi, double before, double& tNear, int& face);

// A flat cylinder standing on its axis z (radius, faces at zLo and zHi): true when the ray
// enters through the top, the bottom or the side between kNearMm and `before`, with the entry
// distance and the outward normal there.
bool enterCylinder(const Eigen::Vector3d& origin, const Eigen::Vector3d& d, double radius,
                   double zLo, double zHi, double before, double& tNear, Eigen::Vector3d& normal);

// A plate (box) or a disc, hanging below its top face at z = 0: the entry distance and the
// outward normal.
bool enterFlatObject(const SceneObject& object, const Eigen::Vector3d& origin,
                     const Eigen::Vector3d& d, double before, double& tNear,
                     Eigen::Vector3d& normal);

}  // namespace vgr::sim
