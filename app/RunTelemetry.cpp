#include "app/RunTelemetry.h"

#include <nlohmann/json.hpp>

#include <numbers>

namespace vgr::app {

namespace {

using nlohmann::json;
constexpr double kDeg = 180.0 / std::numbers::pi;

json toJson(const Vector6d& v) { return json{v[0], v[1], v[2], v[3], v[4], v[5]}; }
json toJson(const Eigen::Vector3d& v) { return json{v.x(), v.y(), v.z()}; }

json tickLine(double t, const RobotState& robot, const ControlStage& control,
              const ControlOutput& out) {
    json line{{"type", "tick"},
              {"t_s", t},
              {"mode", toString(control.mode())},
              {"tool", toJson(poseToVector(robot.toolInBase))},
              {"stop", out.stopRobot}};
    if (out.command) line["command"] = toJson(poseToVector(out.command->targetToolInBase));
    // What the servo saw and did: the axes it regulates (tool frame), its loops' twist (tool
    // frame) and the target-velocity feed-forward (base frame), to explain a run afterwards.
    if (control.mode() == OperatorMode::Tracking ||
        control.mode() == OperatorMode::ContourApproach ||
        control.mode() == OperatorMode::ContourRunning) {
        const PoseServo& servo = control.servo();
        line["servo_measured"] = toJson(servo.measured());
        line["servo_loops"] = toJson(servo.loopOutput());
        line["servo_feed_forward"] = toJson(servo.feedForward());
        Vector6d integral;
        for (Axis a : kAllAxes) integral[static_cast<int>(a)] = servo.controller(a).integral();
        line["servo_integral"] = toJson(integral);
    }
    if (const unsigned reasons = control.limiter().lastReasons(); reasons != 0 && out.command) {
        json limited = json::array();
        for (int r = 0; r < kLimitReasonCount; ++r)
            if (reasons & (1u << r)) limited.push_back(toString(static_cast<LimitReason>(r)));
        line["limited_by"] = limited;
    }
    return line;
}

}  // namespace

std::string frameTelemetryLine(const Frame& frame, const TargetObservation& observation,
                               const sim::CellTruth* truth, const std::string& targetName) {
    json line{{"type", "frame"},
              {"sequence", frame.sequence},
              {"t_s", frame.timestampS},
              {"status", toString(observation.status)},
              {"reason", observation.reason}};
    if (observation.hasPose()) {
        line["target_in_camera_mm"] = toJson(Eigen::Vector3d(observation.pose.translation()));
        line["visible_area_ratio"] = observation.quality.visibleAreaRatio;
        line["trusted"] = observation.quality.trusted;
        line["target_yaw_deg"] = observation.yawRad * kDeg;
        line["outline"] = toString(observation.quality.outline);  // the yaw is modulo its symmetry
        line["target_velocity_mm_s"] = toJson(observation.velocityMmS);  // camera axes
        line["target_acceleration_mm_s2"] = toJson(observation.accelerationMmS2);
    }
    const sim::ObjectTruth* t = truth ? truth->find(targetName) : nullptr;
    if (t != nullptr) {
        const Eigen::Vector3d p = truth->cameraInBase.inverse() * t->poseInBase.translation();
        line["truth_in_camera_mm"] = toJson(p);
        const Eigen::Vector3d axis =
            truth->cameraInBase.linear().transpose() * t->poseInBase.linear().col(0);
        line["truth_yaw_deg"] = std::atan2(axis.y(), axis.x()) * kDeg;
        line["truth_velocity_mm_s"] =  // camera axes
            toJson(Eigen::Vector3d(truth->cameraInBase.linear().transpose() * t->velocityMmS));
    }
    return line.dump();
}

std::string tickTelemetryLine(double t, const RobotState& robot, const ControlStage& control,
                              const ControlOutput& out) {
    return tickLine(t, robot, control, out).dump();
}

}  // namespace vgr::app
