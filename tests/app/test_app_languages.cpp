// The window in each language it ships, at its default size, over the real-time simulated cell:
// the translation is the one loaded (not the English sources), no text is cut or said twice
// (idle, after a failed pick's long hint, on the tuning tab, in the Connect and calibration
// dialogs), and a screenshot per language is saved for a person to look at. Chinese needs a CJK
// font: without one the glyphs would be empty boxes that "fit", so the test fails and names the
// package instead.
#include "ui/DriverDialog.h"
#include "ui/ImageView.h"
#include "ui/LanguageMenu.h"
#include "ui/Languages.h"
#include "ui/MainWindow.h"
#include "ui/ModeBar.h"
#include "ui/TuningPanel.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QFontDatabase>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include "CellWindowFixture.h"
#include "ModalDialog.h"
#include "ScreenshotDir.h"
#include "TextFit.h"

using namespace vgr;

namespace {

// What the window title reads in each language: proof the translation in use is that one.
QString expectedTitle(const QString& code) {
    if (code == QLatin1String("de")) return QStringLiteral("VGR-Bedienung");
    if (code == QLatin1String("zh_CN")) return QStringLiteral("VGR 操作台");
    return QStringLiteral("VGR Operator");
}

QStringList problems(test::CellWindowFixture& app) {
    app.window().refresh();
    return test::overflowingTexts(&app.window()) + test::repeatedTexts(&app.window());
}

}  // namespace

class LanguagesTest : public QObject {
    Q_OBJECT
  private slots:
    void cleanup() { (void)ui::installTranslations(QStringLiteral("en")); }

    void everyLanguageFitsAtTheDefaultSize_data() {
        QTest::addColumn<QString>("code");
        for (const ui::Language& l : ui::builtinLanguages())
            QTest::newRow(qPrintable(l.code)) << l.code;
    }

    void everyLanguageFitsAtTheDefaultSize() {
        QFETCH(QString, code);
        if (code == QLatin1String("zh_CN"))
            QVERIFY2(!QFontDatabase::families(QFontDatabase::SimplifiedChinese).isEmpty(),
                     "no font with Simplified Chinese glyphs: install fonts-wqy-microhei or "
                     "fonts-noto-cjk (packaging/install-deps.sh does)");
        QCOMPARE(ui::installTranslations(code), code);
        test::CellWindowFixture app("sim:paper-tracking");
        QVERIFY2(app.ok(), app.error().c_str());
        QCOMPARE(app.window().size(), QSize(1500, 920));
        QCOMPARE(app.window().windowTitle(), expectedTitle(code));
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        app.pump(0.3);
        QStringList found = problems(app);
        const QString shot = test::screenshotPath(QStringLiteral("app_language_%1.png").arg(code));
        app.window().grab().save(shot);
        qInfo("%s: %s", qPrintable(code), qPrintable(shot));
        QVERIFY2(found.isEmpty(), qPrintable(found.join('\n')));

        // A pick on the bare table: the longest hint an operator meets early, in both bars.
        ui::ImageView* view = app.window().imageView();
        QTest::mouseClick(view, Qt::LeftButton, {},
                          view->imageToWidget(QPointF(197.5, 382.5)).toPoint());
        app.pump(1.5);
        found = problems(app);
        app.window().grab().save(
            test::screenshotPath(QStringLiteral("app_language_%1_failed_pick.png").arg(code)));
        QVERIFY2(found.isEmpty(), qPrintable(found.join('\n')));

        // The tuning tab: the gains, the auto-tune and the step test panels.
        app.window().sideTabs()->setCurrentWidget(app.window().tuningPanel());
        app.pump(0.3);
        found = problems(app);
        const QString tuning =
            test::screenshotPath(QStringLiteral("app_language_%1_tuning.png").arg(code));
        app.window().grab().save(tuning);
        qInfo("%s: %s", qPrintable(code), qPrintable(tuning));
        QVERIFY2(found.isEmpty(), qPrintable(found.join('\n')));

        // The dialogs of the Cell menu, at the size they open at.
        ui::DriverDialog connect(
            {QStringLiteral("cell:paper-tracking"), QStringLiteral("sim:contour-car")},
            QStringLiteral("cell:paper-tracking"), &app.window());
        connect.show();
        QVERIFY(QTest::qWaitForWindowExposed(&connect));
        found = test::overflowingTexts(&connect);
        connect.grab().save(
            test::screenshotPath(QStringLiteral("app_language_%1_connect.png").arg(code)));
        QVERIFY2(found.isEmpty(), qPrintable(found.join('\n')));
        connect.close();
        for (const char* action : {"CalibrateStereoAction", "CalibrateHandEyeAction"}) {
            auto* open = app.window().findChild<QAction*>(QLatin1String(action));
            QVERIFY(open != nullptr);
            open->trigger();
            app.pump(0.5);
            QWidget* dialog = QApplication::activeWindow();
            for (QWidget* w : QApplication::topLevelWidgets())
                if (w->isVisible() && w != &app.window() && qobject_cast<QDialog*>(w)) dialog = w;
            QVERIFY(dialog != nullptr && dialog != &app.window());
            found = test::overflowingTexts(dialog);
            dialog->grab().save(test::screenshotPath(
                QStringLiteral("app_language_%1_%2.png").arg(code, QLatin1String(action))));
            QVERIFY2(found.isEmpty(), qPrintable(found.join('\n')));
            dialog->close();
            app.pump(0.1);
        }
    }

    void theChoiceIsRememberedAndSaidForTheNextStart() {
        test::CellWindowFixture app("sim:paper-tracking");
        QVERIFY2(app.ok(), app.error().c_str());
        QMenu* menu = app.window().languageMenu()->menu();
        QVERIFY(menu != nullptr);
        QAction* german = nullptr;
        for (QAction* a : menu->actions())
            if (a->objectName() == QLatin1String("Language_de")) german = a;
        QVERIFY(german != nullptr);
        QCOMPARE(german->text(), QStringLiteral("Deutsch"));
        QString said;
        test::whenDialogOpens<QMessageBox>(this, [&said](QMessageBox& box) {
            said = box.text();
            box.accept();
        });
        german->trigger();
        QCOMPARE(ui::savedLanguage(app.store()), QStringLiteral("de"));
        // Said in the language in use and in the one chosen.
        QVERIFY2(said.startsWith(QStringLiteral("The new language is used when vgr-operator "
                                                "starts again.")),
                 qPrintable(said));
        QVERIFY2(said.contains(QStringLiteral("Die neue Sprache gilt")), qPrintable(said));
        // System default again: no language stored.
        for (QAction* a : menu->actions())
            if (a->objectName() == QLatin1String("LanguageSystem")) {
                test::whenDialogOpens<QMessageBox>(this, [](QMessageBox& box) { box.accept(); });
                a->trigger();
            }
        QCOMPARE(ui::savedLanguage(app.store()), QString());
    }
};

QTEST_MAIN(LanguagesTest)
#include "test_app_languages.moc"
