#pragma once
// View → Language: the system's language or one of the built-in ones, remembered in QSettings
// ("ui/language"). The window's texts are set when it is built, so a new choice takes effect
// on the next start; the menu says so, in the language chosen as well.

#include <QObject>
#include <QString>

class QMenu;
class QSettings;
class QWidget;

namespace vgr::ui {

class LanguageMenu : public QObject {
    Q_OBJECT
  public:
    // Adds the submenu to `parentMenu`, the remembered choice checked; `window` parents the
    // message box (none: no box, as in tests).
    LanguageMenu(QMenu* parentMenu, QSettings& store, QWidget* window);

    QMenu* menu() const { return menu_; }
    // The message shown after a choice (the tests read it instead of a modal box's text).
    static QString restartMessage(const QString& code);

  signals:
    void languageChosen(const QString& code);  // empty: the system's

  private:
    void choose(const QString& code);

    QMenu* menu_ = nullptr;
    QSettings& store_;
    QWidget* window_ = nullptr;
};

}  // namespace vgr::ui
