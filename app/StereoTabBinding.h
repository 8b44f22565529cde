#pragma once
// Connects the window's Stereo tab to the open cell's camera: the tab learns whether the camera
// has a stereo matcher and its settings; the operator's edits go to the camera as a message
// (StereoMatching::setMatcherSettings: the matching thread applies them before its next pair);
// Save writes the settings into the cell file's "stereo_matcher" block in a worker
// (saveStereoMatcherIntoCellFile), so the GUI thread does no file I/O, and tells the tab how it
// went. A cell read from no file is saved whole through Cell → Save, which asks where.

#include "app/CellSession.h"
#include "ui/MainWindow.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <memory>

namespace vgr::app {

// The cell file the cell was read from; empty for a built-in cell or a bare driver URI.
QString cellFilePathOf(const CellSession& cell);

class StereoTabBinding : public QObject {
    Q_OBJECT
  public:
    StereoTabBinding(ui::MainWindow& window, CellSession& cell);
    // Disconnects from the tab; a save still running finishes on its own (it holds only copies).
    ~StereoTabBinding() override;

  private:
    void apply(const stereo::StereoMatcherSettings& settings);
    void save(const QString& path, const stereo::StereoMatcherSettings& settings);

    ui::MainWindow& window_;
    CellSession& cell_;
    std::unique_ptr<QFutureWatcher<QString>> saving_;
    QString savingPath_;
};

}  // namespace vgr::app
