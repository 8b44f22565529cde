#pragma once
// ABB Externally Guided Motion, position guidance (EGMActPose / EGMRunPose): the robot driver.
//
// The facade (this class) is what the runtime calls; every call returns at once. An I/O thread
// owns the UDP socket bound to the configured port: it answers each EgmRobot from the
// configured controller with one EgmSensor built from the newest command (EgmGuidance), reads
// the command from a small locked slot and never waits for the control thread, and reports a
// lost link in state() within the link timeout. disconnect() is a bounded stop-and-wait.
//
// A lost link, or the motors going off or EGM or RAPID stopping while the robot is guided,
// disables the driver: commands are refused until setEnabled(true), which the runtime calls
// when the operator starts a motion, so nothing moves on its own when the link comes back.
//
// Poses pass through as the controller's TCP in its work object (mm, quaternions on the wire;
// Pose here). Logging category: vgr.drivers.egm (messages go to the error handler).

#include "drivers/Robot.h"
#include "drivers/egm/EgmSettings.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

namespace vgr::egm {

class EgmDriver final : public Robot {
  public:
    using Clock = std::function<double()>;  // seconds; the clock of commands and states
    // `clock` must be the runtime's clock (RobotPort::clock): command time stamps and the
    // state's time stamp are compared with it.
    EgmDriver(EgmSettings settings, Clock clock);
    ~EgmDriver() override;

    Status connect() override;  // binds the port and starts the I/O thread
    void disconnect() override;
    Status setEnabled(bool enabled) override;
    Status send(const RobotCommand& command) override;
    void stopNow() override;
    RobotState state() const override;
    RobotLinkStatus linkStatus() const override;
    std::string describe() const override;
    void setErrorHandler(std::function<void(const std::string&)> handler) override;

    struct Counters {
        std::uint64_t datagrams = 0;   // every datagram read from the socket
        std::uint64_t answered = 0;    // EgmSensor sent
        std::uint64_t guided = 0;      // ...of which carried a command (not a hold)
        std::uint64_t clamped = 0;     // ...of which were limited by the settings
        std::uint64_t duplicates = 0;  // not answered again
        std::uint64_t late = 0;        // older than the newest, answered
        std::uint64_t tooOld = 0;      // too far behind, dropped
        std::uint64_t malformed = 0;   // not a valid EgmRobot
        std::uint64_t oversized = 0;   // larger than an EGM message can be
        std::uint64_t strangers = 0;   // from another address
        std::uint64_t sendFailures = 0;
        std::uint64_t linkLosses = 0;
        std::uint64_t sessions = 0;
        std::uint64_t seqnoGaps = 0;
        std::uint64_t resyncs = 0;      // seqno resynchronized after a corrupted one
        bool realtimePriority = false;  // the I/O thread got SCHED_FIFO
    };
    Counters counters() const;
    // EgmRobot received (kernel stamp) -> EgmSensor sent, in ms: the newest samples (up to 4096).
    std::vector<double> replyLatenciesMs() const;
    std::uint16_t localPort() const;  // after connect(); useful with port 0 in tests
    const EgmSettings& settings() const { return settings_; }

  private:
    struct Shared;
    static void run(std::shared_ptr<Shared> shared);

    EgmSettings settings_;
    std::shared_ptr<Shared> shared_;
    std::thread worker_;
};

}  // namespace vgr::egm
