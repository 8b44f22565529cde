#pragma once
// The Record button and what the recording is doing: elapsed time, frames written and size on
// disk, or why it stopped (a write failed, the disk is nearly full). It asks the application's
// SessionRecorder to start and stop, and reads its progress on the window's refresh timer; the
// recording itself runs on the recorder's thread, never on the GUI's.

#include "core/recording/SessionRecorder.h"

#include <QWidget>

class QLabel;
class QSettings;
class QToolButton;

namespace vgr::ui {

class RecordControls : public QWidget {
    Q_OBJECT
  public:
    explicit RecordControls(QSettings& store, QWidget* parent = nullptr);

    void setRecorder(SessionRecorder* recorder);  // nullptr: no cell, nothing to record
    bool recording() const;
    // Starts a new take in a new folder under `parent` (recording-YYYYMMDD-hhmmss).
    bool startUnder(const QString& parent);
    // Asks for the folder the takes go under (remembered), then starts.
    void chooseFolderAndStart();
    void stop();
    // Reads the recorder's progress; the window calls this on its refresh timer.
    void refresh();

    QToolButton* recordButton() const { return button_; }
    QString statusText() const;
    QString lastFolder() const { return lastDir_; }

  signals:
    void message(const QString& text);

  private:
    void onButton();

    QSettings& store_;
    SessionRecorder* recorder_ = nullptr;
    QToolButton* button_ = nullptr;
    QLabel* status_ = nullptr;
    std::uint64_t shownTake_ = 0;
    bool wasActive_ = false;
    QString lastDir_;
};

}  // namespace vgr::ui
