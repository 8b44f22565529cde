#include "core/perception/TargetObservation.h"

namespace vgr {

const char* toString(TargetStatus status) {
    switch (status) {
        case TargetStatus::Locked:
            return "locked";
        case TargetStatus::Ambiguous:
            return "ambiguous";
        case TargetStatus::Occluded:
            return "occluded";
        case TargetStatus::Lost:
            return "lost";
        case TargetStatus::NoTarget:
            return "no target";
    }
    return "unknown";
}

}  // namespace vgr
