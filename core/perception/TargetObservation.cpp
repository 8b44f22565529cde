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

const char* toString(OutlineSymmetry symmetry) {
    switch (symmetry) {
        case OutlineSymmetry::Unknown:
            return "unknown";
        case OutlineSymmetry::HalfTurn:
            return "half turn";
        case OutlineSymmetry::QuarterTurn:
            return "quarter turn";
        case OutlineSymmetry::Round:
            return "round";
    }
    return "unknown";
}

}  // namespace vgr
