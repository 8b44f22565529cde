#pragma once
// Keeps the window on a cell: owns the CellSession, and answers the window's requests to
// connect to another driver, open a cell file (Cell → Open, Open recent) or save the cell with
// the gains and settings in use (Cell → Save, atomically). A cell that fails to open is
// reported and the previous one opened again.

#include "app/CellRecorder.h"
#include "app/CellSession.h"
#include "app/StereoTabBinding.h"
#include "ui/MainWindow.h"

#include <QObject>
#include <QString>

#include <functional>
#include <memory>

namespace vgr::app {

class CellWindowController : public QObject {
    Q_OBJECT
  public:
    // `warn` tells the operator what went wrong (a message box in the app).
    CellWindowController(ui::MainWindow& window, std::unique_ptr<CellSession> cell,
                         AppOptions options, std::function<void(const QString&)> warn);
    ~CellWindowController() override;

    CellSession* cell() const { return cell_.get(); }
    // "cell:FILE_OR_NAME" or a driver URI; false (and warned) when it failed.
    bool openUri(const std::string& uri);
    bool saveCell(const std::string& path);

  private:
    void showCell();
    void closeCell();  // the recording ends and is closed, then the cell stops

    ui::MainWindow& window_;
    std::unique_ptr<CellSession> cell_;
    std::unique_ptr<CellRecorder> recorder_;       // of cell_'s camera; destroyed before it
    std::unique_ptr<StereoTabBinding> stereoTab_;  // on cell_'s camera; destroyed before it
    AppOptions options_;
    std::function<void(const QString&)> warn_;
};

}  // namespace vgr::app
