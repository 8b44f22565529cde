#pragma once
// Relay auto-tune of one axis: start, progress, the identified ultimate gain and period, the
// proposed gains, and Apply. The predicted step response of the proposal goes to the step
// chart so the operator sees what the gains would do before applying them.

#include "core/runtime/OperatorSession.h"

#include <QWidget>

#include <memory>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace vgr::ui {

class AutotunePanel : public QWidget {
    Q_OBJECT
  public:
    explicit AutotunePanel(QWidget* parent = nullptr);

    // Returns true when the run is new or changed since the last call.
    bool showAutotune(const std::shared_ptr<const AutotuneRun>& run);
    QString resultText() const;
    QPushButton* applyButton() const { return apply_; }

  signals:
    void autotuneRequested(vgr::Axis axis);
    void applyRequested(vgr::Axis axis, const vgr::PidGains& gains);

  private:
    QComboBox* axis_ = nullptr;
    QPushButton* start_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* result_ = nullptr;
    QPushButton* apply_ = nullptr;
    std::shared_ptr<const AutotuneRun> shown_;
};

}  // namespace vgr::ui
