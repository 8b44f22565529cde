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

CellWindowController::~CellWindowController() {
    // The window lets go of the session before the cell stops and joins its threads.
    window_.setSession(nullptr);
    cell_.reset();
}

bool CellWindowController::openUri(const std::string& uri) {
    window_.setSession(nullptr);
    const std::string previous = cell_ ? cell_->uri() : std::string();
    cell_.reset();  // stops the robot and joins the old cell's threads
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
    window_.setHandTargetMover(cell_->handTargetMover());
    const std::string& uri = cell_->uri();
    // A cell read from a file is saved back into it; built-in cells and bare drivers are not.
    const bool fromFile =
        uri.rfind("cell:", 0) == 0 && cell_->cellFile().source.rfind("built-in:", 0) != 0;
    window_.cellMenu()->setCurrentFile(fromFile ? QString::fromStdString(uri.substr(5))
                                                : QString());
    window_.setWindowTitle(QString("vgr-operator — %1").arg(QString::fromStdString(uri)));
}

}  // namespace vgr::app
