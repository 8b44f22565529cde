#pragma once
// The status bar's live figures: camera frame rate, perception time, control loop rate and
// jitter, camera-to-command latency, robot link and mode, the controller link a driver reports
// (address, motors, guidance and program states, message rate and jitter, answer time, age of
// the newest message), and limit/watchdog counters.

#include "core/runtime/OperatorSession.h"

#include <QObject>

class QLabel;
class QStatusBar;

namespace vgr::ui {

class LoopStatusBar : public QObject {
    Q_OBJECT
  public:
    explicit LoopStatusBar(QStatusBar* bar);
    void showSnapshot(const SessionSnapshot& snapshot);
    QString summary() const;  // all fields as one line (tests, logs)
    QString linkToolTip() const;

  private:
    QLabel* addField(const QString& tip, const QString& widest);

    QStatusBar* bar_;
    QLabel* camera_;
    QLabel* perception_;
    QLabel* control_;
    QLabel* latency_;
    QLabel* robot_;
    QLabel* link_;
    QLabel* counters_;
};

}  // namespace vgr::ui
