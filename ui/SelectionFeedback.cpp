#include "ui/SelectionFeedback.h"

#include "core/perception/TargetObservation.h"
#include "ui/ModeBar.h"

namespace vgr::ui {

QString SelectionFeedback::clicked(QPoint pixel, bool startsAtOnce, const SessionSnapshot* shown,
                                   std::int64_t nowMs) {
    pending_ = true;
    pixel_ = pixel;
    startsAtOnce_ = startsAtOnce;
    frameAtClick_ = shown && shown->frame ? shown->frame->sequence : 0;
    clickedAtMs_ = nowMs;
    return tr("Selecting the target at (%1, %2)…").arg(pixel.x()).arg(pixel.y());
}

std::optional<QString> SelectionFeedback::answer(const SessionSnapshot& s, std::int64_t nowMs) {
    if (!pending_) return std::nullopt;
    const std::uint64_t seen = s.observation ? s.observation->frameSequence : 0;
    // A playback that loops starts its sequence again: a smaller number is a newer frame too.
    const bool applied = seen >= frameAtClick_ + kFramesToAnswer || seen + 100 < frameAtClick_;
    const bool hasTarget = s.observation && (s.observation->status == TargetStatus::Locked ||
                                             s.observation->status == TargetStatus::Ambiguous ||
                                             s.observation->status == TargetStatus::Occluded);
    const QString at = QStringLiteral("(%1, %2)").arg(pixel_.x()).arg(pixel_.y());
    const bool timedOut = nowMs - clickedAtMs_ >= kAnswerTimeoutMs;
    if (!applied) {
        if (!timedOut) return std::nullopt;
        pending_ = false;
        return tr("No answer to the click at %1: no new camera frame came").arg(at);
    }
    if (hasTarget && s.mode == OperatorMode::Tracking) {
        pending_ = false;
        return tr("Target selected at %1: tracking").arg(at);
    }
    if (hasTarget && !startsAtOnce_) {
        pending_ = false;
        return tr("Target selected at %1: press Start to track").arg(at);
    }
    if (hasTarget) {
        // Tracking starts on the control thread's next tick: wait for it, or say why not.
        if (!timedOut && s.mode == OperatorMode::Idle) return std::nullopt;
        pending_ = false;
        const QString why = detailWithoutMode(s.mode, QString::fromStdString(s.statusText));
        return tr("Target selected at %1, but the robot is not tracking: %2")
            .arg(at, why.isEmpty() ? modeLabel(s.mode) : why);
    }
    // The tracker publishes the frame's observation a moment before its reason reaches the
    // snapshot: while the state is still the control stage's plain idle text, wait for it.
    if (s.mode == OperatorMode::Idle && s.statusText == "idle: select a target" && !timedOut)
        return std::nullopt;
    pending_ = false;
    // The same reason the mode bar shows beside the mode.
    QString why = detailWithoutMode(s.mode, QString::fromStdString(s.statusText));
    if (why.isEmpty() && s.observation) why = QString::fromStdString(s.observation->reason);
    return why.isEmpty() ? tr("Nothing selected at %1").arg(at)
                         : tr("Nothing selected at %1: %2").arg(at, why);
}

}  // namespace vgr::ui
