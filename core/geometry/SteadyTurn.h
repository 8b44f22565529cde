#pragma once
// Motion along a steady turn: a point whose velocity rotates about a fixed axis at a constant
// rate (a coordinated turn). The motion filter coasts a hidden turntable target this way, and
// the servo extrapolates a turning target this way over the loop's latency.

#include <Eigen/Core>

namespace vgr {

struct TurnMotion {
    Eigen::Vector3d displacement;  // mm
    Eigen::Vector3d velocity;      // mm/s, at the end of the interval
};

// After `dtS` seconds, for a point moving at `velocity` whose velocity turns about the unit
// `axis` at `rateRadS`: p + v_n dt + sin(w dt) / w v_p + (1 - cos(w dt)) / w (n x v_p), with v_n
// the part of v along the axis (kept) and v_p the rest. A negligible turn is a straight line.
TurnMotion turnAtSteadyRate(const Eigen::Vector3d& velocity, const Eigen::Vector3d& axis,
                            double rateRadS, double dtS);

}  // namespace vgr
