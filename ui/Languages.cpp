#include "ui/Languages.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

#include <memory>

namespace vgr::ui {
namespace {

// Where the translations are looked for, the installed (updatable) folder first.
QStringList translationFolders() {
    return {QDir(QCoreApplication::applicationDirPath())
                .filePath(QStringLiteral("../share/vgr-operator/translations")),
            QStringLiteral(":/i18n")};
}

// Loads vgr-operator_CODE.qm for `locale` from the first folder that has one.
bool loadApplicationTranslation(QTranslator& translator, const QLocale& locale) {
    for (const QString& folder : translationFolders())
        if (translator.load(locale, QStringLiteral("vgr-operator"), QStringLiteral("_"), folder))
            return true;
    return false;
}

QLocale localeOf(const QString& code) { return code.isEmpty() ? QLocale::system() : QLocale(code); }

// The translators in use: replaced as a whole when the language changes.
std::unique_ptr<QTranslator>& applicationTranslator() {
    static std::unique_ptr<QTranslator> t;
    return t;
}
std::unique_ptr<QTranslator>& qtTranslator() {
    static std::unique_ptr<QTranslator> t;
    return t;
}

}  // namespace

const std::vector<Language>& builtinLanguages() {
    static const std::vector<Language> languages{
        {QStringLiteral("en"), QStringLiteral("English")},
        {QStringLiteral("de"), QStringLiteral("Deutsch")},
        {QStringLiteral("zh_CN"), QStringLiteral("简体中文")},
    };
    return languages;
}

QString savedLanguage(const QSettings& store) {
    return store.value(QStringLiteral("ui/language")).toString();
}

void saveLanguage(QSettings& store, const QString& code) {
    store.setValue(QStringLiteral("ui/language"), code);
}

QString resolveLanguage(const QString& code) {
    // An explicit English, or a system whose first ui language is English, needs nothing:
    // QTranslator::load would otherwise go on to the next ui language (en_US, de_DE → German).
    const QLocale locale = localeOf(code);
    if (locale.language() == QLocale::English || locale.language() == QLocale::C)
        return QStringLiteral("en");
    QTranslator probe;
    if (!loadApplicationTranslation(probe, locale)) return QStringLiteral("en");
    return probe.language().isEmpty() ? locale.name() : probe.language();
}

QString installTranslations(const QString& code) {
    for (auto* t : {&applicationTranslator(), &qtTranslator()}) {
        if (*t) QCoreApplication::removeTranslator(t->get());
        t->reset();
    }
    const QString language = resolveLanguage(code);
    if (language == QLatin1String("en")) return language;
    const QLocale locale(language);
    auto app = std::make_unique<QTranslator>();
    if (!loadApplicationTranslation(*app, locale)) return QStringLiteral("en");
    QCoreApplication::installTranslator(app.get());
    applicationTranslator() = std::move(app);
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt.get());
        qtTranslator() = std::move(qt);
    }
    return language;
}

QString translatedInto(const QString& code, const char* context, const char* text) {
    const QString language = resolveLanguage(code);
    if (language == QLatin1String("en")) return QString::fromUtf8(text);
    QTranslator t;
    if (!loadApplicationTranslation(t, QLocale(language))) return {};
    return t.translate(context, text);
}

}  // namespace vgr::ui
