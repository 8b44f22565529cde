#pragma once
// The real-time runtime (docs/architecture.md, "Threads"): a tracker thread that waits for each new
// camera frame and runs perception, and a control thread at a fixed rate that runs the six loops
// and sends one command per tick. They talk through newest-value mailboxes; the GUI reads coalesced
// snapshots and sends operator actions as messages, so no call here blocks the caller on a worker.
//
// The runtime knows the hardware only through ports (functions), so core stays free of drivers.

#include "core/runtime/ControlStage.h"
#include "core/runtime/LatencyHistogram.h"
#include "core/runtime/Mailbox.h"
#include "core/runtime/OperatorSession.h"
#include "core/runtime/RunStatistics.h"
#include "core/runtime/TrackingStage.h"

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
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

// What the runtime measured since it was made, for soak and latency runs: read it after
// shutdown() (or between lockstep steps), never while the threads run. Each thread writes its
// own fields, into histograms allocated up front, so measuring costs the tick no allocation.
struct RuntimeMeasurements {
    // Tracker thread.
    std::uint64_t framesProcessed = 0;
    std::uint64_t firstFrameSequence = 0;  // of the frames the tracker saw (0: none)
    std::uint64_t lastFrameSequence = 0;
    LatencyHistogram deliveryMs;    // frame capture to the tracker taking it
    LatencyHistogram perceptionMs;  // the tracking stage's own time per frame
    // Control thread.
    std::uint64_t controlTicks = 0;
    std::uint64_t lateTicks = 0;          // started more than half a period after their deadline
    LatencyHistogram tickLatenessMs;      // tick start minus its deadline (threads only)
    LatencyHistogram captureToCommandMs;  // frame capture to the first command computed from it
    double lastCommandedCaptureS = -1.0;

    // Frames the camera delivered between the first and the last the tracker saw.
    std::uint64_t framesDelivered() const {
        return firstFrameSequence ? lastFrameSequence - firstFrameSequence + 1 : 0;
    }
};

struct RuntimeSettings {
    PerceptionConfig perception;
    ControlSettings control;
    SafetyLimits limits;
    GainProfile gains;
    bool startTrackingOnSelect = true;  // the paper's behaviour; else the operator presses Start
    double snapshotRateHz = 30.0;
    double contourPreviewS = 0.25;  // contour slant measured this far ahead at the set speed
    // Real-time (SCHED_FIFO) priority of the control thread, 1..99; 0 leaves it at the normal
    // priority. Needs the right to it (RLIMIT_RTPRIO, "rtprio" in limits.conf, or
    // CAP_SYS_NICE); without it the thread runs at normal priority and schedulingNote() says so.
    int controlThreadPriority = 0;
};

class RealtimeRuntime final : public OperatorSession {
  public:
    RealtimeRuntime(Mailbox<Frame>& frames, Intrinsics intrinsics, RobotPort robot,
                    RuntimeSettings settings);
    ~RealtimeRuntime() override;

    void start();
    // Stops the robot, then joins both threads (each wakes at least every 50 ms).
    void shutdown();
    const RuntimeMeasurements& measurements() const { return measured_; }
    // How the control thread is scheduled: "normal priority", "real-time priority N", or why
    // the real-time priority was refused. Set by start().
    const std::string& schedulingNote() const { return schedulingNote_; }
    // Lockstep, instead of start(): the owner advances the cell's clock by one control period,
    // then calls this on its own thread; the newest frame, if it is new, goes through the
    // tracker, then one control tick runs: the code the two threads run, in a fixed order, so
    // a seed gives the same run. `wallS` is the time the loop figures are measured on.
    void stepLockstep(double wallS);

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
    bool canDragHandTarget() const override { return static_cast<bool>(handTargetDragger_); }
    void dragHandTarget(cv::Point2i pixel) override;

    // The simulated cell's hand-moved target; set before start().
    void setHandTargetDragger(std::function<void(cv::Point2i)> dragger) {
        handTargetDragger_ = std::move(dragger);
    }
    void setStartTrackingOnSelect(bool on) { startOnSelect_ = on; }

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
    void trackerLoop();
    void trackFrame(const Frame& frame);  // tracker thread (or lockstep)
    void controlLoop();
    void controlTick(double wallS);  // control thread (or lockstep)
    void apply(const Action& action, const RobotState& robot, double nowS);
    void publishSnapshot(double nowS, const RobotState& robot,
                         const std::shared_ptr<const TargetObservation>& observation);

    Mailbox<Frame>& frames_;
    Intrinsics intrinsics_;
    RobotPort robot_;
    RuntimeSettings settings_;
    PoseHistory cameraPoses_;
    TrackingStage tracking_;
    ControlStage control_;  // control thread only
    Mailbox<TargetObservation> observations_;
    Mailbox<SessionSnapshot> snapshots_;
    std::function<void(cv::Point2i)> handTargetDragger_;

    mutable std::mutex actionMutex_;
    std::vector<Action> actions_;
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
    std::atomic<bool> quit_{false};
    std::atomic<double> cameraFps_{0.0};
    std::atomic<double> perceptionMs_{0.0};
    std::thread trackerThread_;
    std::thread controlThread_;

    double lastFrameS_ = -1.0;             // tracker thread only
    std::uint64_t lockstepFrameSeen_ = 0;  // lockstep only
    std::vector<Action> pendingActions_;   // control thread only, allocated once
    LoopRateMeter loopRate_;               // control thread only
    double lastSnapshotS_ = -1.0;          // control thread only
    double latencyMs_ = 0.0;               // control thread only
    RuntimeMeasurements measured_;         // each field written by one thread (see there)
    std::string schedulingNote_ = "normal priority";
};

}  // namespace vgr
