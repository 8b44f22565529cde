#include "core/robot/RobotTypes.h"

#include <algorithm>

namespace vgr {

const char* toString(RobotMode mode) {
    switch (mode) {
        case RobotMode::Disconnected:
            return "disconnected";
        case RobotMode::Idle:
            return "idle";
        case RobotMode::Moving:
            return "moving";
        case RobotMode::Fault:
            return "fault";
    }
    return "unknown";
}

Pose extrapolatedToolPose(const RobotState& state, double timeS, double maxAheadS) {
    const double dt = std::clamp(timeS - state.timestampS, 0.0, maxAheadS);
    Pose p = state.toolInBase;
    if (!(dt > 0.0) || !state.toolVelocity.allFinite()) return p;
    p.translation() += state.toolVelocity.head<3>() * dt;
    const Eigen::Vector3d w = state.toolVelocity.tail<3>();
    if (w.norm() * dt > 0.0)
        p.linear() =
            Eigen::AngleAxisd(w.norm() * dt, w.normalized()).toRotationMatrix() * p.linear();
    return p;
}

}  // namespace vgr
