#pragma once
// The state the simulated cell shares with its camera and robot facades: scene, object motion,
// robot dynamics, the simulated clock and the frame pipeline. Facades and worker threads hold
// it by shared_ptr, so it outlives whichever of them goes last.
//
// Locking: `robotMutex_` guards the dynamics, the robot flags and the clock; `overrideMutex_`
// the dragged objects; `framesMutex_` the frame pipeline and frame truths; `handlerMutex_` the
// error handlers (called outside every lock). The renderer is used by one thread at a time:
// the lockstep caller, or the camera thread while real time runs (advanceTo is refused then).

#include "core/robot/RobotTypes.h"
#include "core/stereo/StereoMatcherControls.h"
#include "core/stereo/StereoPipeline.h"
#include "drivers/Camera.h"
#include "drivers/sim/ObjectMotion.h"
#include "drivers/sim/RobotDynamics.h"
#include "drivers/sim/Scene.h"
#include "drivers/sim/SimCell.h"
#include "drivers/sim/StereoRenderer.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace vgr::sim {

class SimCellCore {
  public:
    static constexpr double kRobotStepS = 0.001;

    SimCellCore(Scene scene, std::uint64_t seed);

    const Scene& scene() const { return scene_; }
    const Intrinsics& intrinsics() const { return intrinsics_; }

    // Clock.
    double now() const;
    std::vector<std::shared_ptr<const Frame>> advanceTo(double timeS);
    Status startRealtime(const std::shared_ptr<SimCellCore>& self, int threadPriority);
    std::string schedulingNote() const {
        std::lock_guard lock(lockstepMutex_);
        return schedulingNote_;
    }
    void stopRealtime();
    bool realtimeRunning() const { return realtime_.load(); }

    // Truth.
    std::vector<ObjectState> objectStatesAt(double timeS) const;
    CellTruth truthAt(double timeS) const;
    std::optional<CellTruth> truthOfFrame(std::uint64_t sequence) const;
    void setObjectOverride(const std::string& name, std::optional<Pose> poseInBase);
    void setStereoFocus(std::optional<stereo::StereoFocus> focus);
    // With "depth": "matched": the matcher's focus and settings (drivers/StereoMatching.h);
    // nullptr for a ray-cast camera.
    stereo::StereoMatcherControls* matcherControls() { return matcherControls_.get(); }
    void followExternalTool(std::function<Pose(double)> source);
    std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& pointInBase) const;
    std::optional<Eigen::Vector3d> surfacePointAtPixel(const CellTruth& truth,
                                                       const Eigen::Vector2d& pixel) const;

    // Robot facade.
    Status robotConnect();
    void robotDisconnect();
    Status robotSetEnabled(bool enabled);
    Status robotSend(const RobotCommand& command);
    void robotStopNow();
    RobotState robotState() const;
    void setRobotErrorHandler(std::function<void(const std::string&)> handler);

    // Camera facade.
    void setPublishing(bool on) { publishing_.store(on); }
    bool publishing() const { return publishing_.load(); }
    FrameMailbox& frames() { return mailbox_; }
    void setCameraErrorHandler(ErrorHandler handler);

  private:
    struct PendingFrame {
        double deliveryS;
        std::shared_ptr<const Frame> frame;
    };
    // Steps the robot (caller holds robotMutex_) to the last 1 ms tick at or before `timeS`.
    void stepRobotLocked(double timeS);
    Pose cameraPoseAtLocked(double timeS) const;  // extrapolated within the current tick
    // Captures and renders frame `index` at its capture time; robot already stepped there.
    std::shared_ptr<const Frame> captureFrame(std::uint64_t index, const Pose& cameraInBase);
    void deliver(const std::shared_ptr<const Frame>& frame);
    void robotLoop();
    void cameraLoop();
    void reportRobot(const std::string& message);
    void reportCamera(const std::string& message);
    double frameTime(std::uint64_t index) const {
        return static_cast<double>(index) / scene_.camera.fps;
    }

    const Scene scene_;
    const std::uint64_t seed_;
    const Intrinsics intrinsics_;
    std::vector<ObjectMotionModel> motions_;
    StereoRenderer renderer_;
    // With "depth": "matched": the stereo camera's pipeline, run on the rendered pair; used by
    // whichever thread renders (as the renderer is).
    std::unique_ptr<stereo::StereoPipeline> matcher_;
    std::unique_ptr<stereo::StereoMatcherControls> matcherControls_;  // with matcher_
    stereo::StereoResult matched_;

    mutable std::mutex robotMutex_;
    RobotDynamics dynamics_;
    std::uint64_t robotSteps_ = 0;
    bool connected_ = false;
    bool enabled_ = false;
    std::uint64_t clampedCommands_ = 0;
    bool clampIncidentOpen_ = false;
    std::deque<std::pair<double, Pose>> poseHistory_;
    std::function<Pose(double)> externalTool_;  // set: the camera rides on an external robot

    mutable std::mutex overrideMutex_;
    std::map<std::string, Pose> overrides_;

    mutable std::mutex framesMutex_;
    std::uint64_t nextFrameIndex_ = 0;
    std::deque<PendingFrame> pendingFrames_;
    std::deque<CellTruth> frameTruths_;
    FrameMailbox mailbox_;
    std::atomic<bool> publishing_{false};

    std::mutex handlerMutex_;
    std::function<void(const std::string&)> robotErrorHandler_;
    ErrorHandler cameraErrorHandler_;

    // Real time.
    mutable std::mutex lockstepMutex_;  // advanceTo and start/stop of real time exclude each other
    std::string schedulingNote_ = "normal priority";  // under lockstepMutex_
    std::atomic<bool> realtime_{false};
    std::atomic<bool> stopRequested_{false};
    std::mutex wakeMutex_;
    std::condition_variable wake_;
    std::atomic<double> lockstepClockS_{0.0};
    std::atomic<std::int64_t> realtimeStartNs_{0};  // steady clock at startRealtime
    std::atomic<double> realtimeBaseS_{0.0};        // simulated time at startRealtime
    std::thread robotThread_;
    std::thread cameraThread_;
    std::atomic<int> threadsRunning_{0};
    bool overrunReported_ = false;  // camera thread only
};

}  // namespace vgr::sim
