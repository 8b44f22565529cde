#include "ui/CellMenu.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>

namespace vgr::ui {

namespace {

const QString kCellFilter = QObject::tr("Cell files (*.json)");

QString folderOfRecent(const UiSettings& settings) {
    return settings.recentCells.isEmpty() ? QString()
                                          : QFileInfo(settings.recentCells.first()).absolutePath();
}

}  // namespace

CellMenu::CellMenu(QMenu* menu, UiSettings& settings, std::function<void()> remember,
                   QWidget* dialogParent)
    : QObject(menu),
      settings_(settings),
      remember_(std::move(remember)),
      dialogParent_(dialogParent) {
    QAction* open = menu->addAction(tr("&Open cell…"));
    open->setObjectName("OpenCellAction");
    open->setShortcut(QKeySequence::Open);
    open->setToolTip(tr("Open a cell file: its drivers, mount, limits, gains and perception"));
    connect(open, &QAction::triggered, this, &CellMenu::chooseFileToOpen);
    recent_ = menu->addMenu(tr("Open &recent"));
    recent_->setObjectName("RecentCellsMenu");
    save_ = menu->addAction(tr("&Save cell"));
    save_->setObjectName("SaveCellAction");
    save_->setShortcut(QKeySequence::Save);
    save_->setToolTip(tr("Save the cell with the gains and settings in use into its file"));
    connect(save_, &QAction::triggered, this, [this] {
        if (current_.isEmpty())
            chooseFileToSave();
        else
            save(current_);
    });
    QAction* saveAs = menu->addAction(tr("Save cell &as…"));
    saveAs->setObjectName("SaveCellAsAction");
    saveAs->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+S"), QKeySequence::PortableText));
    connect(saveAs, &QAction::triggered, this, &CellMenu::chooseFileToSave);
    rebuildRecent();
}

void CellMenu::setCurrentFile(const QString& path) { current_ = path; }

void CellMenu::open(const QString& path) {
    // The next start opens this cell again, as it does the last one connected to.
    settings_.driverUri = QStringLiteral("cell:") + QFileInfo(path).absoluteFilePath();
    remember(path);
    emit openRequested(path);
}

void CellMenu::save(const QString& path) { emit saveRequested(path); }

void CellMenu::saveFinished(const QString& path, const QString& error) {
    if (!error.isEmpty()) {
        emit message(tr("Cell not saved: %1").arg(error));
        QMessageBox::warning(dialogParent_, tr("Save cell"), error);
        return;
    }
    current_ = path;
    remember(path);
    emit message(tr("Cell saved to %1").arg(path));
}

void CellMenu::chooseFileToOpen() {
    QFileDialog dialog(dialogParent_, tr("Open cell"), folderOfRecent(settings_), kCellFilter);
    dialog.setObjectName("OpenCellDialog");
    dialog.setFileMode(QFileDialog::ExistingFile);
    dialog.setAcceptMode(QFileDialog::AcceptOpen);
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return;
    open(dialog.selectedFiles().first());
}

void CellMenu::chooseFileToSave() {
    const QString start = current_.isEmpty() ? folderOfRecent(settings_) : current_;
    QFileDialog dialog(dialogParent_, tr("Save cell"), start, kCellFilter);
    dialog.setObjectName("SaveCellDialog");
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setDefaultSuffix("json");
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return;
    save(dialog.selectedFiles().first());
}

void CellMenu::rebuildRecent() {
    recent_->clear();
    for (const QString& path : settings_.recentCells) {
        QAction* a = recent_->addAction(QDir::toNativeSeparators(path));
        a->setToolTip(path);
        connect(a, &QAction::triggered, this, [this, path] { open(path); });
    }
    recent_->setEnabled(!settings_.recentCells.isEmpty());
}

void CellMenu::remember(const QString& path) {
    rememberRecentCell(settings_, QFileInfo(path).absoluteFilePath());
    rebuildRecent();
    if (remember_) remember_();
}

}  // namespace vgr::ui
