#pragma once
// Esc and Space stop the robot from anywhere in the application, dialogs included. Installed
// on the QApplication, so no focused widget can swallow the keys first. Esc still reaches the
// widget (a dialog closes, an edit is cancelled); Space is consumed so that it never presses a
// focused button, except in text fields, where it types a space.

#include <QObject>

#include <functional>

class QKeyEvent;

namespace vgr::ui {

class StopKeyFilter : public QObject {
    Q_OBJECT
  public:
    explicit StopKeyFilter(std::function<void()> stop, QObject* parent = nullptr);

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    bool isPropagationOfLast(QObject* watched, const QKeyEvent* event) const;

    std::function<void()> stop_;
    const QKeyEvent* lastEvent_ = nullptr;
    quint64 lastTimestamp_ = 0;
    QObject* lastReceiver_ = nullptr;
};

}  // namespace vgr::ui
