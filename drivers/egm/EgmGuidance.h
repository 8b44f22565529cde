#pragma once
// The sensor side of the EGM protocol, without sockets: for each controller message it decides
// the answer. Pure and single-threaded (the driver's I/O thread owns it), so the rules are
// tested directly:
//  - a duplicate of a message already answered is not answered again; a message older than the
//    newest is answered but does not move the state (three such in sequence resynchronize on
//    them: the newest seqno came from a corrupted datagram); a seqno far behind the newest, or
//    the first message after a lost link, starts a new session (the controller restarted);
//  - the first answer of a session is the feedback pose, so nothing jumps;
//  - motion is commanded only while the motors are on, EGM runs and the driver is enabled, from
//    a command that is fresh and was issued after the robot became guidable (a command from
//    before a stop, a lost link or a motors-off never moves it);
//  - otherwise the answer holds the pose the robot had when guidance ended;
//  - every target is clamped near the feedback and rate-limited, and never non-finite.

#include "core/robot/RobotTypes.h"
#include "drivers/egm/EgmMessages.h"
#include "drivers/egm/EgmSettings.h"

#include <cstdint>
#include <optional>

namespace vgr::egm {

struct TimedCommand {
    RobotCommand command;
    double receivedS = 0.0;  // when the control thread handed it over (driver clock)
};

class EgmGuidance {
  public:
    explicit EgmGuidance(const EgmSettings& settings) : settings_(settings) {}

    enum class Kind { Newest, Late, Duplicate, TooOld };
    struct Decision {
        Kind kind = Kind::Newest;
        bool answer = false;      // send `reply`
        bool newSession = false;  // this message started a session
        bool guiding = false;     // the reply carries the command, not a hold
        bool clamped = false;     // the command was limited to stay within the settings
        SensorCorrection reply;
    };
    // `nowS`: when the message arrived; `enabled`: the operator's enable.
    Decision onReport(const RobotReport& report, double nowS,
                      const std::optional<TimedCommand>& command, bool enabled);
    // No message for the link timeout: the next message starts a new session.
    void linkLost();
    bool inSession() const { return inSession_; }
    // Since when the robot has been guidable without a break (+inf while it is not).
    double guidableSinceS() const { return guidableSinceS_; }
    std::uint64_t sessions() const { return sessions_; }
    std::uint64_t seqnoGaps() const { return gaps_; }
    std::uint64_t resyncs() const { return resyncs_; }

  private:
    Kind classify(std::uint32_t seqno);
    Pose limitTarget(const Pose& desired, const Pose& feedback, double dt, bool& clamped) const;

    EgmSettings settings_;
    bool inSession_ = false;
    std::uint32_t newestSeqno_ = 0;
    std::uint64_t seenWindow_ = 0;  // bit k: newestSeqno_ - k was seen
    std::uint32_t replySeqno_ = 0;
    double sessionStartS_ = 0.0;
    double lastReplyS_ = 0.0;
    double guidableSinceS_ = 0.0;
    bool holding_ = true;
    Pose hold_ = Pose::Identity();
    Pose lastTarget_ = Pose::Identity();
    Pose feedback_ = Pose::Identity();  // of the newest message
    std::uint64_t sessions_ = 0;
    std::uint64_t gaps_ = 0;
    static constexpr int kLateRunToResync = 3;
    int lateRun_ = 0;
    std::uint32_t lastLateSeqno_ = 0;
    std::uint64_t resyncs_ = 0;
};

}  // namespace vgr::egm
