#include "FuzzTargets.h"

#include <array>

namespace vgr::fuzz {

std::span<const FuzzTarget> fuzzTargets() {
    static const std::array<FuzzTarget, 9> targets{{
        {"scene_json", checkSceneJson},
        {"gain_profile_json", checkGainProfileJson},
        {"limits_json", checkLimitsJson},
        {"cell_file", checkCellFile},
        {"recording_session", checkRecordingSession},
        {"pcd", checkPcd},
        {"stereo_calibration_yaml", checkStereoCalibrationYaml},
        {"hand_eye_calibration_yaml", checkHandEyeCalibrationYaml},
        {"command_line", checkCommandLine},
    }};
    return targets;
}

}  // namespace vgr::fuzz
