#include "ui/LanguageMenu.h"

#include "ui/Languages.h"

#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

namespace vgr::ui {

namespace {
constexpr const char* kRestart =
    QT_TRANSLATE_NOOP("LanguageMenu", "The new language is used when vgr-operator starts again.");
}  // namespace

LanguageMenu::LanguageMenu(QMenu* parentMenu, QSettings& store, QWidget* window)
    : QObject(parentMenu), store_(store), window_(window) {
    menu_ = parentMenu->addMenu(tr("&Language"));
    menu_->setObjectName("LanguageMenu");
    auto* group = new QActionGroup(menu_);
    const QString saved = savedLanguage(store_);
    QAction* system = menu_->addAction(tr("&System default"));
    system->setObjectName("LanguageSystem");
    system->setData(QString());
    system->setCheckable(true);
    system->setChecked(saved.isEmpty());
    group->addAction(system);
    menu_->addSeparator();
    // The names as their speakers write them: someone who cannot read the current language
    // still finds their own.
    for (const Language& l : builtinLanguages()) {
        QAction* a = menu_->addAction(l.nativeName);
        a->setObjectName(QStringLiteral("Language_%1").arg(l.code));
        a->setData(l.code);
        a->setCheckable(true);
        a->setChecked(saved == l.code);
        group->addAction(a);
    }
    connect(group, &QActionGroup::triggered, this,
            [this](QAction* a) { choose(a->data().toString()); });
}

QString LanguageMenu::restartMessage(const QString& code) {
    const QString here = QCoreApplication::translate("LanguageMenu", kRestart);
    const QString there = translatedInto(code, "LanguageMenu", kRestart);
    return there.isEmpty() || there == here ? here : here + QStringLiteral("\n\n") + there;
}

void LanguageMenu::choose(const QString& code) {
    if (code == savedLanguage(store_)) return;
    saveLanguage(store_, code);
    store_.sync();
    emit languageChosen(code);
    if (window_) {
        QMessageBox box(QMessageBox::Information, tr("Language"), restartMessage(code),
                        QMessageBox::Ok, window_);
        box.setObjectName("LanguageRestartMessage");
        box.exec();
    }
}

}  // namespace vgr::ui
