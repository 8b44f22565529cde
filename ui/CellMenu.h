#pragma once
// The cell file entries of the Cell menu: Open, Open recent, Save and Save as. Choosing a file
// asks whoever opened the session to open or save it (openRequested, saveRequested): the
// window knows no cell file format, the app does. Recent files, and the opened cell as the one
// to start with next time, are remembered in UiSettings.

#include "ui/UiSettings.h"

#include <QObject>
#include <QString>

#include <functional>

class QAction;
class QMenu;
class QWidget;

namespace vgr::ui {

class CellMenu : public QObject {
    Q_OBJECT
  public:
    // Adds its entries to `menu`; `remember` writes the settings back when the recents change.
    CellMenu(QMenu* menu, UiSettings& settings, std::function<void()> remember,
             QWidget* dialogParent);

    // The file the open cell was read from; empty for a built-in cell or a bare driver, which
    // Save then saves under a new name.
    void setCurrentFile(const QString& path);
    const QString& currentFile() const { return current_; }

    // What Open, Open recent and Save do once the file is known.
    void open(const QString& path);
    void save(const QString& path);
    // The outcome of a save the app made; an empty error is success.
    void saveFinished(const QString& path, const QString& error);

    QMenu* recentMenu() const { return recent_; }
    QAction* saveAction() const { return save_; }

  signals:
    void openRequested(const QString& path);
    void saveRequested(const QString& path);
    void message(const QString& text);

  private:
    void chooseFileToOpen();
    void chooseFileToSave();
    void rebuildRecent();
    void remember(const QString& path);

    UiSettings& settings_;
    std::function<void()> remember_;
    QWidget* dialogParent_;
    QMenu* recent_ = nullptr;
    QAction* save_ = nullptr;
    QString current_;
};

}  // namespace vgr::ui
