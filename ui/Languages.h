#pragma once
// The languages the window speaks, and loading their translations. English is the sources'
// language (no translation); the others are translations/vgr-operator_CODE.ts, compiled to .qm
// and embedded as :/i18n, also installed in share/vgr-operator/translations, where a plant can
// drop an updated one: that one is read first. Qt's own texts (standard dialog buttons) come
// from qtbase_CODE.qm where qt6-translations-l10n installed it.

#include <QSettings>
#include <QString>

#include <vector>

namespace vgr::ui {

struct Language {
    QString code;        // "en", "de", "zh_CN"
    QString nativeName;  // as its speakers write it: the menu shows it untranslated
};

// English first, then every built-in translation.
const std::vector<Language>& builtinLanguages();

// The operator's choice in QSettings ("ui/language"): a code, or empty for the system's.
QString savedLanguage(const QSettings& store);
void saveLanguage(QSettings& store, const QString& code);

// The language to speak for `code` (empty: the system's ui languages, first one translated);
// "en" when no translation fits.
QString resolveLanguage(const QString& code);

// Replaces the application's translators by those of `code` (empty: the system's): the
// application's and Qt's. Returns the language now in use ("en" when none was found). Call
// before the window is built: its texts are set once, when it is made.
QString installTranslations(const QString& code);

// `text` of `context` as the translation of `code` says it, or empty without one: a message
// about a language chosen for the next start can be said in that language too.
QString translatedInto(const QString& code, const char* context, const char* text);

}  // namespace vgr::ui
