#pragma once
// Proposes the robot poses for a hand-eye calibration: tilts of the flange about a pivot in
// front of the camera (where the board is), about at least two axes, at a small and a large
// angle each way, around the start pose. Every pose and the straight move to it from the one
// before are checked against the safety limits' workspace, and the planned move speed against
// their speed limits, before anything moves. Poses that fail are listed with their reason and
// left out.

#include "core/common/Status.h"
#include "core/control/SafetyLimits.h"
#include "core/geometry/Pose.h"

#include <string>
#include <vector>

namespace vgr::calib {

struct HandEyePoseSettings {
    // The point the tilts turn about, in the flange frame: the board's centre as the start pose
    // sees it (roughly the camera's standoff along the flange's z axis).
    Eigen::Vector3d pivotInFlange{0.0, 0.0, 500.0};
    double smallAngleDeg = 12.5;
    double largeAngleDeg = 25.0;
    int poseCount = 16;  // 12 to 20
    // Planned speeds of the moves between poses: must stay within the limits.
    double moveSpeedMmS = 60.0;
    double moveAngularSpeedDegS = 10.0;
};

struct PlannedPose {
    Pose flangeInBase = Pose::Identity();
    std::string label;           // e.g. "tilt about x +12.5 deg, about y -12.5 deg"
    std::string refusal;         // empty: the pose may be visited
    double moveDurationS = 0.0;  // the planned move from the pose before
    bool accepted() const { return refusal.empty(); }
};

struct HandEyePosePlan {
    std::vector<PlannedPose> poses;  // in visiting order; refused ones are skipped
    double returnDurationS = 0.0;    // the planned move from the last pose back to the start
    int acceptedCount() const;
};

Status validate(const HandEyePoseSettings& settings, const SafetyLimits& limits);
// The plan starts and ends at `startFlangeInBase`; the positions checked against the workspace
// are of the flange (the pose the robot is commanded in).
Result<HandEyePosePlan> planHandEyePoses(const Pose& startFlangeInBase,
                                         const HandEyePoseSettings& settings,
                                         const SafetyLimits& limits);

}  // namespace vgr::calib
