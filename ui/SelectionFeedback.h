#pragma once
// What a click on the image led to, for the status bar. The tracker answers a pick on its next
// frame, so the window cannot say "tracking" when the click is made: it says "selecting…", then,
// once a frame the pick was applied to is in a snapshot, the same outcome the mode bar shows
// (tracking, selected, or why nothing was selected).

#include "core/runtime/OperatorSession.h"

#include <QCoreApplication>
#include <QPoint>
#include <QString>

#include <cstdint>
#include <optional>

namespace vgr::ui {

class SelectionFeedback {
    Q_DECLARE_TR_FUNCTIONS(SelectionFeedback)
  public:
    // The tracker may be in the middle of a frame when the click comes, and the camera may have
    // published newer ones the GUI has not shown: a pick is surely applied this many frames on.
    static constexpr std::uint64_t kFramesToAnswer = 3;
    static constexpr std::int64_t kAnswerTimeoutMs = 3000;

    // A track click at `pixel`; `shown` is the newest snapshot when it was made (may be null).
    // Returns the hint to show while the tracker has not answered.
    QString clicked(QPoint pixel, bool startsAtOnce, const SessionSnapshot* shown,
                    std::int64_t nowMs);
    // The hint once the pick is answered (the click is then forgotten); empty while waiting.
    std::optional<QString> answer(const SessionSnapshot& snapshot, std::int64_t nowMs);
    bool pending() const { return pending_; }
    void cancel() { pending_ = false; }

  private:
    bool pending_ = false;
    QPoint pixel_;
    bool startsAtOnce_ = true;
    std::uint64_t frameAtClick_ = 0;
    std::int64_t clickedAtMs_ = 0;
};

}  // namespace vgr::ui
