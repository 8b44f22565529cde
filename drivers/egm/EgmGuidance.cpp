#include "drivers/egm/EgmGuidance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vgr::egm {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();
// A seqno this far behind the newest is a controller that restarted, not a late datagram.
constexpr std::uint32_t kRestartGap = 1000;
// Rate limiting assumes at least this interval and at most this one between answers (a late
// first answer must not allow a large step; a burst of back-to-back answers must not stall).
constexpr double kMinAnswerIntervalS = 0.001;
constexpr double kMaxAnswerIntervalS = 0.008;

Pose limitRelative(const Pose& from, const Pose& to, double maxMm, double maxRad, bool& limited) {
    Pose out = to;
    const Eigen::Vector3d d = to.translation() - from.translation();
    if (d.norm() > maxMm) {
        out.translation() = from.translation() + d * (maxMm / d.norm());
        limited = true;
    }
    const Eigen::AngleAxisd r(to.linear() * from.linear().transpose());
    if (std::abs(r.angle()) > maxRad) {
        out.linear() =
            Eigen::AngleAxisd(std::copysign(maxRad, r.angle()), r.axis()).toRotationMatrix() *
            from.linear();
        limited = true;
    }
    return out;
}

}  // namespace

EgmGuidance::Kind EgmGuidance::classify(std::uint32_t seqno) {
    const std::uint32_t ahead = seqno - newestSeqno_;  // modulo 2^32
    if (ahead != 0 && ahead < 0x80000000u) {
        if (ahead > 1) ++gaps_;
        seenWindow_ = ahead >= 64 ? 1u : (seenWindow_ << ahead) | 1u;
        newestSeqno_ = seqno;
        lateRun_ = 0;
        return Kind::Newest;
    }
    const std::uint32_t behind = newestSeqno_ - seqno;
    if (behind >= 64) return Kind::TooOld;
    const std::uint64_t bit = std::uint64_t{1} << behind;
    if (seenWindow_ & bit) return Kind::Duplicate;
    seenWindow_ |= bit;
    // Reordering makes single late messages. Late ones in a row, each the one after the last,
    // mean the newest seqno was wrong (a corrupted datagram that still parsed): resynchronize
    // on the controller's own sequence instead of ignoring its state until it catches up.
    lateRun_ = (lateRun_ > 0 && seqno == lastLateSeqno_ + 1) ? lateRun_ + 1 : 1;
    lastLateSeqno_ = seqno;
    if (lateRun_ >= kLateRunToResync) {
        newestSeqno_ = seqno;
        seenWindow_ = 1;
        lateRun_ = 0;
        ++resyncs_;
        return Kind::Newest;
    }
    return Kind::Late;
}

Pose EgmGuidance::limitTarget(const Pose& desired, const Pose& feedback, double dt,
                              bool& clamped) const {
    // Near the feedback, so a wild command cannot pull the arm far from where it is...
    Pose t = limitRelative(feedback, desired, settings_.maxDeviationMm, settings_.maxDeviationRad,
                           clamped);
    // ...and no faster than the speed limits from the previous answer.
    const double interval = std::clamp(dt, kMinAnswerIntervalS, kMaxAnswerIntervalS);
    return limitRelative(lastTarget_, t, settings_.maxSpeedMmS * interval,
                         settings_.maxAngularSpeedRadS * interval, clamped);
}

void EgmGuidance::linkLost() {
    inSession_ = false;
    guidableSinceS_ = kNever;
    holding_ = true;
}

EgmGuidance::Decision EgmGuidance::onReport(const RobotReport& report, double nowS,
                                            const std::optional<TimedCommand>& command,
                                            bool enabled) {
    Decision d;
    const std::uint32_t behind = newestSeqno_ - report.seqno;
    if (!inSession_ || (behind >= kRestartGap && behind < 0x80000000u)) {
        inSession_ = true;
        d.newSession = true;
        ++sessions_;
        newestSeqno_ = report.seqno;
        seenWindow_ = 1;
        replySeqno_ = 0;
        sessionStartS_ = nowS;
        lastReplyS_ = nowS;
        guidableSinceS_ = kNever;
        holding_ = true;
        hold_ = lastTarget_ = feedback_ = report.feedback;
        d.kind = Kind::Newest;
    } else {
        d.kind = classify(report.seqno);
    }
    if (d.kind == Kind::Duplicate || d.kind == Kind::TooOld) return d;
    if (d.kind == Kind::Newest) feedback_ = report.feedback;

    const bool guidable =
        enabled && report.motors == MotorState::On && report.motion == MotionState::Running;
    if (!guidable) {
        guidableSinceS_ = kNever;
    } else if (guidableSinceS_ == kNever) {
        guidableSinceS_ = nowS;
    }
    const bool fresh = command && nowS - command->receivedS <= settings_.commandTimeoutS &&
                       command->command.timestampS >= guidableSinceS_;

    Pose target = feedback_;
    Vector6d speed = Vector6d::Zero();
    if (guidable && fresh && !d.newSession) {
        speed = command->command.velocityFeedForward;
        const double v = speed.head<3>().norm(), w = speed.tail<3>().norm();
        if (v > settings_.maxSpeedMmS) speed.head<3>() *= settings_.maxSpeedMmS / v;
        if (w > settings_.maxAngularSpeedRadS) speed.tail<3>() *= settings_.maxAngularSpeedRadS / w;
        // The command was meant for when it was handed over; this answer leaves up to a control
        // period later. Carried along its feed-forward to now (within the command timeout, as
        // freshness ensures), it reaches the arm where an in-process arm would have it, instead
        // of lagging by speed x age (0.5 mm at 100 mm/s on average, 2.5 mm at 500).
        RobotState commanded;
        commanded.toolInBase = command->command.targetToolInBase;
        commanded.toolVelocity = speed;
        commanded.timestampS = command->receivedS;
        const Pose carried = extrapolatedToolPose(commanded, nowS, settings_.commandTimeoutS);
        target = limitTarget(carried, feedback_, nowS - lastReplyS_, d.clamped);
        if (!target.matrix().allFinite() || !speed.allFinite()) {
            target = feedback_;
            speed.setZero();
        } else {
            holding_ = false;
            d.guiding = true;
        }
    }
    if (!d.guiding) {
        // Guidance ended (or never began): hold the pose the robot had then. While it cannot be
        // guided, follow the feedback, so that guidance resumes from where the robot is.
        if (!holding_ || !guidable) hold_ = feedback_;
        holding_ = true;
        target = hold_;
    }
    lastTarget_ = target;
    lastReplyS_ = nowS;
    d.answer = true;
    d.reply.seqno = ++replySeqno_;
    d.reply.timeMs = static_cast<std::uint32_t>(std::max(0.0, (nowS - sessionStartS_) * 1000.0));
    d.reply.target = target;
    d.reply.speed = speed;
    return d;
}

}  // namespace vgr::egm
