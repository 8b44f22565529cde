#include "core/calibration/HandEyePoseGenerator.h"

#include <cmath>
#include <cstdio>

namespace vgr::calib {

namespace {

constexpr double kRad = 3.14159265358979323846 / 180.0;

std::string tiltLabel(double xDeg, double yDeg, double zDeg) {
    std::string label;
    char part[48];
    const std::pair<char, double> tilts[] = {{'x', xDeg}, {'y', yDeg}, {'z', zDeg}};
    for (const auto& [axis, deg] : tilts) {
        if (deg == 0.0) continue;
        std::snprintf(part, sizeof part, "%sabout %c %+.1f deg", label.empty() ? "tilt " : ", ",
                      axis, deg);
        label += part;
    }
    return label;
}

// The first point of the straight move from a to b that leaves the box, if any.
bool moveLeavesBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const SafetyLimits& l,
                   Eigen::Vector3d& where) {
    constexpr int kSteps = 20;
    for (int i = 0; i <= kSteps; ++i) {
        const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / kSteps);
        if ((p.array() < l.workspaceMin.array()).any() ||
            (p.array() > l.workspaceMax.array()).any()) {
            where = p;
            return true;
        }
    }
    return false;
}

}  // namespace

int HandEyePosePlan::acceptedCount() const {
    int n = 0;
    for (const auto& p : poses) n += p.accepted() ? 1 : 0;
    return n;
}

Status validate(const HandEyePoseSettings& s, const SafetyLimits& limits) {
    if (s.poseCount < 12 || s.poseCount > 20)
        return Status::failure("poseCount " + std::to_string(s.poseCount) +
                               ": a hand-eye plan has 12 to 20 poses");
    if (!(s.smallAngleDeg > 0.0 && s.smallAngleDeg < s.largeAngleDeg && s.largeAngleDeg <= 45.0))
        return Status::failure("tilt angles must satisfy 0 < small < large <= 45 degrees");
    if (!s.pivotInFlange.allFinite() || s.pivotInFlange.norm() < 50.0)
        return Status::failure("the pivot must lie at least 50 mm in front of the flange");
    if (!(s.moveSpeedMmS > 0.0 && s.moveSpeedMmS <= limits.maxLinearSpeed))
        return Status::failure("the planned move speed " + std::to_string(s.moveSpeedMmS) +
                               " mm/s exceeds the linear speed limit " +
                               std::to_string(limits.maxLinearSpeed) + " mm/s");
    if (!(s.moveAngularSpeedDegS > 0.0 && s.moveAngularSpeedDegS * kRad <= limits.maxAngularSpeed))
        return Status::failure("the planned turn rate " + std::to_string(s.moveAngularSpeedDegS) +
                               " deg/s exceeds the angular speed limit " +
                               std::to_string(limits.maxAngularSpeed / kRad) + " deg/s");
    return Status::success();
}

Result<HandEyePosePlan> planHandEyePoses(const Pose& start, const HandEyePoseSettings& s,
                                         const SafetyLimits& limits) {
    using R = Result<HandEyePosePlan>;
    if (auto v = validate(s, limits); !v) return R::failure("hand-eye poses: " + v.message());
    const Eigen::Vector3d startPosition = start.translation();
    if ((startPosition.array() < limits.workspaceMin.array()).any() ||
        (startPosition.array() > limits.workspaceMax.array()).any())
        return R::failure("hand-eye poses: the start pose lies outside the workspace");

    // Tilts about x and y at both angles each way (8), the four diagonals at the small angle,
    // then turns about z combined with a small tilt, so that three axes are covered.
    const double a = s.smallAngleDeg, b = s.largeAngleDeg;
    std::vector<Eigen::Vector3d> tilts{
        {a, 0, 0},  {-a, 0, 0}, {0, a, 0},   {0, -a, 0},  {b, 0, 0},  {-b, 0, 0},  {0, b, 0},
        {0, -b, 0}, {a, a, 0},  {-a, -a, 0}, {a, -a, 0},  {-a, a, 0}, {a, 0, b},   {-a, 0, -b},
        {0, a, -b}, {0, -a, b}, {b, a, 0},   {-b, -a, 0}, {a, b, a},  {-a, -b, -a}};
    tilts.resize(static_cast<std::size_t>(s.poseCount));

    HandEyePosePlan plan;
    Pose previous = start;
    const Pose pivot = Pose(Eigen::Translation3d(s.pivotInFlange));
    for (const Eigen::Vector3d& t : tilts) {
        PlannedPose p;
        p.label = tiltLabel(t.x(), t.y(), t.z());
        const Eigen::Matrix3d turn = (Eigen::AngleAxisd(t.z() * kRad, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(t.y() * kRad, Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(t.x() * kRad, Eigen::Vector3d::UnitX()))
                                         .toRotationMatrix();
        Pose turnPose = Pose::Identity();
        turnPose.linear() = turn;
        p.flangeInBase = start * pivot * turnPose * pivot.inverse();
        const double distance = (p.flangeInBase.translation() - previous.translation()).norm();
        const double angle =
            Eigen::AngleAxisd(previous.linear().transpose() * p.flangeInBase.linear()).angle();
        p.moveDurationS =
            std::max(distance / s.moveSpeedMmS, angle / (s.moveAngularSpeedDegS * kRad));
        Eigen::Vector3d where;
        char reason[160];
        if (moveLeavesBox(previous.translation(), p.flangeInBase.translation(), limits, where)) {
            std::snprintf(reason, sizeof reason,
                          "the move to it leaves the workspace at (%.0f, %.0f, %.0f) mm", where.x(),
                          where.y(), where.z());
            p.refusal = reason;
        } else {
            previous = p.flangeInBase;
        }
        plan.poses.push_back(p);
    }
    // Back to the start, checked like the others.
    Eigen::Vector3d where;
    if (moveLeavesBox(previous.translation(), startPosition, limits, where))
        return R::failure("hand-eye poses: the way back to the start leaves the workspace");
    plan.returnDurationS =
        std::max((startPosition - previous.translation()).norm() / s.moveSpeedMmS,
                 Eigen::AngleAxisd(previous.linear().transpose() * start.linear()).angle() /
                     (s.moveAngularSpeedDegS * kRad));
    if (plan.acceptedCount() < 12)
        return R::failure("hand-eye poses: only " + std::to_string(plan.acceptedCount()) +
                          " of the poses fit in the workspace, at least 12 needed; move the "
                          "start pose towards the workspace's centre");
    return plan;
}

}  // namespace vgr::calib
