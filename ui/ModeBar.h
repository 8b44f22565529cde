#pragma once
// The bar above the views: what a click means (Track / Contour / Step), Start, the state of the
// cell in words and colour, and the large red STOP that always works.

#include "core/runtime/OperatorSession.h"

#include <QColor>
#include <QString>
#include <QWidget>

class QButtonGroup;
class QCheckBox;
class QLabel;
class QPushButton;
class QToolButton;

namespace vgr::ui {

enum class PickMode { Track, Contour, Step };

QString modeLabel(OperatorMode mode);
QColor modeColor(OperatorMode mode);
// "Robot held 40 % of the time: camera data 230 ms old (limit 150 ms)" while a moving mode holds
// for stale data a fifth of the time or more; empty otherwise.
QString holdWarning(const SessionSnapshot& snapshot);
inline constexpr double kHoldWarningFraction = 0.2;
// `detail` without a leading repetition of the mode ("idle: select a target" → "select a
// target" after "Idle"); empty when it says nothing else.
QString detailWithoutMode(OperatorMode mode, const QString& detail);

class ModeBar : public QWidget {
    Q_OBJECT
  public:
    explicit ModeBar(QWidget* parent = nullptr);

    PickMode pickMode() const { return pickMode_; }
    void setPickMode(PickMode mode);
    // "Mode — detail; note": a detail that only repeats the mode is left out; `note` is an
    // addition to it (how often the robot is held).
    void setState(OperatorMode mode, const QString& detail, const QString& note = {});
    void setStartOnSelect(bool startAtOnce);
    bool startOnSelect() const;
    void setCanMovePlate(bool can);
    void setStartEnabled(bool enabled);

    // The state as the operator reads it ("TRACKING — …").
    QString stateText() const;
    QPushButton* stopButton() const { return stop_; }
    QPushButton* startButton() const { return start_; }
    QToolButton* movePlateButton() const { return movePlate_; }

  signals:
    void pickModeChanged(vgr::ui::PickMode mode);
    void startClicked();
    void stopClicked();
    void clearContourClicked();
    void movePlateToggled(bool on);
    void startOnSelectToggled(bool startAtOnce);

  private:
    void updateForMode();

    PickMode pickMode_ = PickMode::Track;
    QButtonGroup* modes_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* stop_ = nullptr;
    QToolButton* clearContour_ = nullptr;
    QToolButton* movePlate_ = nullptr;
    QCheckBox* startOnSelect_ = nullptr;
    QLabel* state_ = nullptr;
};

}  // namespace vgr::ui
