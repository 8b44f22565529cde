#pragma once
// The wiring of the stages that every runtime shares (docs/architecture.md, "Threads"): the
// tracking stage on each camera frame, the control stage on each tick, the operator's actions
// handed between them, and the snapshot the GUI reads. Whoever calls it owns the clock:
// RealtimeRuntime calls processFrame() from its tracker thread and the control side from its
// control thread; the lockstep runner calls both on one thread against the simulated clock.
//
// The cell is known only through ports (functions), so core stays free of drivers.

#include "core/runtime/ControlStage.h"
#include "core/runtime/Mailbox.h"
#include "core/runtime/OperatorSession.h"
#include "core/runtime/RunStatistics.h"
#include "core/runtime/TrackingStage.h"

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <variant>
#include <vector>

namespace vgr {

struct RobotPort {
    std::function<double()> clock;  // seconds, the clock of frame and robot-state timestamps
    std::function<RobotState()> state;
    std::function<Status(const RobotCommand&)> send;
    std::function<void()> stopNow;  // callable from any thread
    // Called on the control thread when the operator starts a motion: a robot that stopped, or
    // whose link was lost, moves again only then. Optional.
    std::function<Status()> enable;
    // The link to the controller, for the GUI (allocates; called at the snapshot rate). Optional.
    std::function<RobotLinkStatus()> linkStatus;
};

struct RuntimeSettings {
    PerceptionConfig perception;
    ControlSettings control;
    SafetyLimits limits;
    GainProfile gains;
    bool startTrackingOnSelect = true;  // the paper's behaviour; else the operator presses Start
    double snapshotRateHz = 30.0;
    double contourPreviewS = 0.25;  // contour slant measured this far ahead at the set speed
};

// One read of the robot at the start of a control tick.
struct RobotSample {
    double nowS = 0.0;  // the port's clock, read after the state so the stamp is not ahead
    RobotState state;
};

class CellLoop : public OperatorSession {
  public:
    CellLoop(Mailbox<Frame>& frames, Intrinsics intrinsics, RobotPort robot,
             RuntimeSettings settings);

    // Tracker side: perception on one frame. What it implies for the loops (tracking starts on
    // the first lock after a click, a contour once its points have depth) is handed to the next
    // control tick.
    TrackingResult processFrame(const Frame& frame);

    // Control side, each tick in this order: sampleRobot() reads the robot and records the
    // camera's pose for the tracker; controlTick() applies the operator's actions, runs the
    // loops, sends the command (or stops the robot) and publishes the snapshot at its rate.
    // A tick is scheduled (on the control rate's grid) or started by a finished frame between
    // them; only scheduled ticks count in the control rate the status bar shows.
    enum class TickKind { Scheduled, OnFrame };
    RobotSample sampleRobot();
    ControlOutput controlTick(const RobotSample& sample, TickKind kind = TickKind::Scheduled);

    // The control stage, for runners that measure a run; read it on the ticking thread only.
    const ControlStage& controlStage() const { return control_; }

    // OperatorSession
    std::shared_ptr<const SessionSnapshot> snapshot() const override;
    void selectTarget(cv::Point2i pixel) override;
    void startTracking() override;
    void setContourPoints(const ContourPoints& points) override;
    void startContour() override;
    void startStepTest(Axis axis, double amplitude, double durationS) override;
    void startAutotune(Axis axis) override;
    void startCalibrationMoves(std::shared_ptr<const calib::HandEyePosePlan> plan) override;
    void calibrationSampleTaken() override;
    SafetyLimits safetyLimits() const override { return settings_.limits; }
    void stop() override;
    GainProfile gains() const override;
    void setGains(const GainProfile& profile) override;

    void setStartTrackingOnSelect(bool on) { startOnSelect_ = on; }

  protected:
    const RuntimeSettings& settings() const { return settings_; }
    void stopRobotNow() {
        if (robot_.stopNow) robot_.stopNow();
    }

  private:
    struct StartTracking {};
    struct StartContour {
        ContourPath path;
    };
    struct StepRequest {
        Axis axis;
        double amplitude;
        double durationS;
    };
    struct AutotuneRequest {
        Axis axis;
    };
    struct GainsRequest {
        GainProfile gains;
    };
    struct FaultRequest {
        std::string why;
    };
    struct CalibrationMovesRequest {
        std::shared_ptr<const calib::HandEyePosePlan> plan;
    };
    struct CalibrationSampleTaken {};
    using Action =
        std::variant<StartTracking, StartContour, StepRequest, AutotuneRequest, GainsRequest,
                     FaultRequest, CalibrationMovesRequest, CalibrationSampleTaken>;

    void post(Action action);
    void apply(const Action& action, const RobotState& robot, double nowS);
    void publishSnapshot(double nowS, const RobotState& robot,
                         const std::shared_ptr<const TargetObservation>& observation);

    Mailbox<Frame>& frames_;
    Intrinsics intrinsics_;
    RobotPort robot_;
    RuntimeSettings settings_;
    PoseHistory cameraPoses_;
    TrackingStage tracking_;
    ControlStage control_;  // control side only
    Mailbox<TargetObservation> observations_;
    Mailbox<SessionSnapshot> snapshots_;

    mutable std::mutex actionMutex_;
    std::vector<Action> actions_;
    std::vector<Action> pending_;  // control side only
    mutable std::mutex gainsMutex_;
    GainProfile gainsCopy_;
    mutable std::mutex contourMutex_;
    std::optional<ContourPoints> contourPoints_;
    std::optional<ContourPath> contourPath_;
    std::string trackerProblem_;
    std::atomic<bool> startOnSelect_{true};
    std::atomic<bool> pendingStartOnLock_{false};
    std::atomic<bool> pendingStartOnContour_{false};  // Start pressed before the path had depth
    std::atomic<bool> stopRequested_{false};

    // Figures for the status bar. Tracker side:
    std::atomic<double> cameraFps_{0.0};
    std::atomic<double> perceptionMs_{0.0};
    double lastFrameS_ = -1.0;
    // Control side: ticks per second over the last second on the wall clock (deadline pacing
    // runs a few ticks back to back after a stall, whose inverted periods would read as
    // thousands of hertz).
    LoopRateMeter loopRate_;
    double lastSnapshotS_ = -1.0;
    double latencyMs_ = 0.0;
    std::chrono::steady_clock::time_point wallEpoch_;
};

}  // namespace vgr
