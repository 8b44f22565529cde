#pragma once
// The controller's side of EGM, for tests and for running the app without a robot: it sends an
// EgmRobot every \SampleRate (4 ms) from one UDP socket to the sensor's port and applies the
// EgmSensor targets it gets back with the simulated arm's dynamics (sim::RobotDynamics: the same
// latency, speed and acceleration limits and workspace as the in-process simulated robot).
//
// Its states can be switched as a real controller's would change: motors off, EGM stopped,
// RAPID stopped, a convergence stop (the target held within the band for the condition time),
// and the controller stopping and coming back with new sequence numbers. A FaultyChannel on each
// direction injects network and message faults. Runs on its own thread; every call returns at
// once.

#include "core/common/Status.h"
#include "core/geometry/Pose.h"
#include "drivers/egm/EgmMessages.h"
#include "drivers/egm/sim/FaultyChannel.h"
#include "drivers/sim/Scene.h"

#include <cstdint>
#include <memory>
#include <string>
#include <thread>

namespace vgr::egm {

struct VirtualControllerSettings {
    std::string sensorHost = "127.0.0.1";  // where the app's EGM driver listens
    std::uint16_t sensorPort = 6510;
    std::string bindHost = "127.0.0.1";  // the controller's own address
    std::uint16_t bindPort = 0;          // 0: any free port
    double sampleRateS = 0.004;          // EGMActPose \SampleRate
    sim::RobotModel robot;               // arm dynamics and its start pose
    FaultSettings toSensor;              // faults on EgmRobot, controller -> sensor
    FaultSettings toController;          // faults on EgmSensor, sensor -> controller
    // Datagrams from a stranger's address (bindHost of the stranger, another loopback address)
    // carrying a report 200 mm off, this often per controller message.
    double strangerRate = 0.0;
    std::string strangerHost = "127.0.0.2";
    // Convergence: EGM stops (MCI STOPPED, convergence met) once the arm has been within these
    // of the target for condTimeS. 0 = never (EGMRunPose \CondTime not reached).
    double convergenceMm = 0.0;
    double convergenceRad = 0.0;
    double condTimeS = 0.0;
    std::uint64_t seed = 1;
};

class VirtualController {
  public:
    explicit VirtualController(VirtualControllerSettings settings);
    ~VirtualController();
    VirtualController(const VirtualController&) = delete;
    VirtualController& operator=(const VirtualController&) = delete;

    Status start();
    void stop();  // bounded stop-and-wait

    // Switches, as the controller's state would change.
    void setMotorsOn(bool on);
    void setEgmRunning(bool running);    // EGMRunPose active or not
    void setRapidRunning(bool running);  // RAPID stopped also stops EGM
    // The controller stops sending (a restart); on resume its seqnos start from a new value.
    void setSending(bool sending);

    struct Snapshot {
        double timeS = 0.0;  // the controller's clock (seconds since start())
        Pose pose = Pose::Identity();
        Vector6d velocity = Vector6d::Zero();
        Pose lastTarget = Pose::Identity();
        bool haveTarget = false;
        MotorState motors = MotorState::On;
        MotionState motion = MotionState::Running;
        ProgramState program = ProgramState::Running;
        bool convergenceMet = false;
        std::uint32_t seqno = 0;
        std::uint64_t sent = 0;              // EgmRobot sent (before faults)
        std::uint64_t received = 0;          // EgmSensor datagrams from the sensor address
        std::uint64_t applied = 0;           // targets given to the arm
        std::uint64_t invalid = 0;           // EgmSensor that did not decode
        std::uint64_t outsideLimits = 0;     // targets beyond the workspace or speed limits
        std::uint64_t whileNotGuidable = 0;  // EgmSensor that differed from the feedback while
                                             // the motors were off or EGM stopped
        std::uint64_t strangerSent = 0;
        double lastSentS = -1.0;   // when the newest EgmRobot left (controller clock)
        double resumedAtS = -1.0;  // when sending resumed after setSending(false)
    };
    Snapshot snapshot() const;
    double now() const;  // the controller's clock: seconds since start()
    std::uint16_t localPort() const;

  private:
    struct Impl;
    std::shared_ptr<Impl> impl_;
    std::thread thread_;
};

}  // namespace vgr::egm
