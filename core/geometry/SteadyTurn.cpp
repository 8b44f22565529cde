#include "core/geometry/SteadyTurn.h"

#include <Eigen/Geometry>

#include <cmath>

namespace vgr {

TurnMotion turnAtSteadyRate(const Eigen::Vector3d& velocity, const Eigen::Vector3d& axis,
                            double rateRadS, double dtS) {
    const double angle = rateRadS * dtS;
    if (std::abs(angle) < 1e-9) return {velocity * dtS, velocity};
    const Eigen::Vector3d alongAxis = axis * axis.dot(velocity);
    const Eigen::Vector3d inPlane = velocity - alongAxis;
    const Eigen::Vector3d displacement = alongAxis * dtS + std::sin(angle) / rateRadS * inPlane +
                                         (1.0 - std::cos(angle)) / rateRadS * axis.cross(inPlane);
    return {displacement, Eigen::AngleAxisd(angle, axis).toRotationMatrix() * velocity};
}

}  // namespace vgr
