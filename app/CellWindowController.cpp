#include "app/CellWindowController.h"

#include "app/CellFileSave.h"
#include "ui/CellMenu.h"

namespace vgr::app {

CellWindowController::CellWindowController(ui::MainWindow& window,
                                           std::unique_ptr<CellSession> cell, AppOptions options,
                                           std::function<void(const QString&)> warn)
    : window_(window),
      cell_(std::move(cell)),
      options_(std::move(options)),
      warn_(std::move(warn)) {
    connect(&window_, &ui::MainWindow::driverChangeRequested, this,
            [this](const QString& uri) { openUri(uri.toStdString()); });
    connect(window_.cellMenu(), &ui::CellMenu::openRequested, this,
            [this](const QString& path) { openUri("cell:" + path.toStdString()); });
    connect(window_.cellMenu(), &ui::CellMenu::saveRequested, this,
            [this](const QString& path) { saveCell(path.toStdString()); });
    showCell();
}

CellWindowController::~CellWindowController() { closeCell(); }

void CellWindowController::closeCell() {
    // The window lets go of the session and the recorder before the cell stops and joins its
    // threads; a recording still running is finished and closed first.
    window_.setRecorder(nullptr);
    window_.setPlayback(nullptr);
    window_.setSession(nullptr);
    stereoTab_.reset();
    if (recorder_) recorder_->stopRecording();
    recorder_.reset();
    cell_.reset();
}

bool CellWindowController::openUri(const std::string& uri) {
    const std::string previous = cell_ ? cell_->uri() : std::string();
    closeCell();  // stops the robot and joins the old cell's threads
    auto opened = CellSession::open(uri, options_);
    const bool ok = opened.ok();
    if (!ok) {
        if (warn_) warn_(QString::fromStdString(opened.error()));
        if (previous.empty()) return false;
        opened = CellSession::open(previous, options_);
        if (!opened) return false;
    }
    cell_ = std::move(opened).value();
    window_.setSession(&cell_->session());
    showCell();
    return ok;
}

bool CellWindowController::saveCell(const std::string& path) {
    if (!cell_) return false;
    CellFile current = cell_->currentCell();
    current.source = path;
    const Status s = saveCellFile(current, path);
    window_.cellMenu()->saveFinished(QString::fromStdString(path),
                                     QString::fromStdString(s.message()));
    return s.ok();
}

void CellWindowController::showCell() {
    if (!cell_) return;
    recorder_ = std::make_unique<CellRecorder>(*cell_);
    window_.setRecorder(recorder_.get());
    window_.setPlayback(cell_->playback());
    window_.setHandTargetMover(cell_->handTargetMover());
    stereoTab_ = std::make_unique<StereoTabBinding>(window_, *cell_);
    // A cell read from a file is saved back into it; built-in cells and bare drivers are not.
    window_.cellMenu()->setCurrentFile(cellFilePathOf(*cell_));
    window_.setWindowTitle(QString("vgr-operator — %1").arg(QString::fromStdString(cell_->uri())));
}

}  // namespace vgr::app
