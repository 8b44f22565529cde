#include "core/robot/RobotTypes.h"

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

}  // namespace vgr
