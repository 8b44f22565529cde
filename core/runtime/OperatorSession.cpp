#include "core/runtime/OperatorSession.h"

namespace vgr {

const char* toString(OperatorMode mode) {
    switch (mode) {
        case OperatorMode::Idle:
            return "idle";
        case OperatorMode::Tracking:
            return "tracking";
        case OperatorMode::TargetLost:
            return "target lost";
        case OperatorMode::ContourApproach:
            return "contour: approaching start";
        case OperatorMode::ContourRunning:
            return "contour running";
        case OperatorMode::StepTest:
            return "step test";
        case OperatorMode::AutoTune:
            return "auto-tune";
        case OperatorMode::Calibrating:
            return "calibrating";
        case OperatorMode::Fault:
            return "fault";
    }
    return "unknown";
}

}  // namespace vgr
