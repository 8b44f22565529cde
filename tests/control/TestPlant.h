#pragma once
// The plant the control tests close their loops on, with the cell's timing: the robot follows an
// absolute pose target after 30 ms, at most 1000 mm/s and 8000 mm/s^2 (3 rad/s, 30 rad/s^2); the
// camera takes a frame every 1/30 s and delivers it 10-40 ms later (uniform, seeded), newest
// first; the controller ticks at 100 Hz. The simulation steps at 1 ms.

#include "core/geometry/Pose.h"
#include "core/robot/RobotTypes.h"

#include <deque>
#include <functional>
#include <optional>
#include <random>

namespace vgr::test {

struct PlantConfig {
    double robotLatencyS = 0.030;
    double maxLinearSpeed = 1000.0;
    double maxLinearAcceleration = 8000.0;
    double maxAngularSpeed = 3.0;
    double maxAngularAcceleration = 30.0;
    double trackingTimeConstantS = 0.010;  // how closely the robot's interpolator follows
    double cameraFps = 30.0;
    double minDeliveryS = 0.010;
    double maxDeliveryS = 0.040;
    double positionNoiseMm = 0.0;  // Gaussian, per frame and coordinate
    double simDtS = 0.001;
    unsigned seed = 7;
};

struct PlantObservation {
    double captureS = 0.0;
    Pose targetInCamera = Pose::Identity();
    Vector6d velocityInCamera = Vector6d::Zero();  // finite difference of the last two frames
    bool velocityValid = false;
    Eigen::Vector3d accelerationInCamera =
        Eigen::Vector3d::Zero();  // the target's own, camera axes
    Pose toolAtCapture = Pose::Identity();
    Vector6d toolVelocityAtCapture = Vector6d::Zero();  // mean over the last frame interval
};

using TargetTrajectory = std::function<Pose(double timeS)>;

class TestPlant {
  public:
    TestPlant(const PlantConfig& config, const Pose& initialTool, TargetTrajectory target);

    void sendCommand(const RobotCommand& command);  // issued now
    void advance(double durationS);

    double nowS() const { return now_; }
    const Pose& toolPose() const { return tool_; }
    Vector6d toolVelocity() const;
    Pose targetPose() const { return target_(now_); }
    const std::optional<PlantObservation>& latestObservation() const { return delivered_; }
    // Where the target is in the tool frame right now (ground truth).
    Pose trueTargetInTool() const { return tool_.inverse(Eigen::Isometry) * target_(now_); }

  private:
    void step();
    void capture();

    PlantConfig config_;
    TargetTrajectory target_;
    double now_ = 0.0;
    Pose tool_;
    Eigen::Vector3d linearVelocity_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d angularVelocity_ = Eigen::Vector3d::Zero();
    std::deque<std::pair<double, Pose>> commands_;  // issue time, target
    Pose activeTarget_;
    int frameIndex_ = 0;
    std::optional<PlantObservation> lastCaptured_;
    std::deque<std::pair<double, PlantObservation>> inFlight_;  // delivery time, frame
    std::optional<PlantObservation> delivered_;
    std::mt19937 rng_;
};

}  // namespace vgr::test
