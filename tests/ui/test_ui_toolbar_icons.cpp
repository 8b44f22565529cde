// The tool bar and transport icons (SVG, :/icons) load, and stand out from the window on the
// operator's dark theme and on a light one (Fusion's standard palette): the window is saved in
// both for a look.
#include "ui/MainWindow.h"
#include "ui/Theme.h"

#include <QApplication>
#include <QSettings>
#include <QStyle>
#include <QStyleFactory>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>

#include "FakeOperatorSession.h"
#include "ScreenshotDir.h"

using namespace vgr;

namespace {

const char* kIcons[] = {"band-pass", "candidates",   "prediction", "axes",
                        "fit-image", "reset-cloud",  "record",     "play",
                        "pause",     "step-forward", "step-back"};

// Mean colour distance of the icon's opaque pixels from `background`.
double contrast(const QImage& icon, const QColor& background) {
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < icon.height(); ++y)
        for (int x = 0; x < icon.width(); ++x) {
            const QColor c = icon.pixelColor(x, y);
            if (c.alpha() < 200) continue;
            sum += std::abs(c.red() - background.red()) + std::abs(c.green() - background.green()) +
                   std::abs(c.blue() - background.blue());
            ++n;
        }
    return n > 0 ? sum / n : 0.0;
}

}  // namespace

class ToolbarIconsTest : public QObject {
    Q_OBJECT
  private slots:
    void iconsStandOutOnDarkAndLightThemes_data() {
        QTest::addColumn<bool>("dark");
        QTest::newRow("dark") << true;
        QTest::newRow("light") << false;
    }

    void iconsStandOutOnDarkAndLightThemes() {
        QFETCH(bool, dark);
        if (dark) {
            ui::applyOperatorTheme(*qApp);
        } else {
            QApplication::setStyle(QStyleFactory::create("Fusion"));
            QApplication::setPalette(QApplication::style()->standardPalette());
        }
        const QColor background = QApplication::palette().color(QPalette::Window);
        for (const char* name : kIcons) {
            const QIcon icon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(name)));
            const QImage image = icon.pixmap(24, 24).toImage();
            QVERIFY2(!image.isNull(), name);
            const double c = contrast(image, background);
            qInfo("%s on %s: contrast %.0f", name, dark ? "dark" : "light", c);
            // Measured: at least 156 on dark (play) and 232 on light (the sum over R, G, B).
            QVERIFY2(c > 130.0, name);
        }
        QTemporaryDir dir;
        QSettings store(dir.filePath("ui.ini"), QSettings::IniFormat);
        test::FakeOperatorSession session;
        ui::MainWindow window(session, store, {"sim:paper-tracking"});
        window.resize(1500, 920);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.refresh();
        const auto bars = window.findChildren<QToolBar*>();
        QVERIFY(bars.size() >= 2);
        for (QToolBar* bar : bars)
            for (QAction* a : bar->actions())
                if (!a->isSeparator() && !a->text().isEmpty())
                    QVERIFY2(!a->icon().isNull(), qPrintable(a->text()));
        window.grab().save(
            test::screenshotPath(dark ? "toolbar_icons_dark.png" : "toolbar_icons_light.png"));
    }
};

QTEST_MAIN(ToolbarIconsTest)
#include "test_ui_toolbar_icons.moc"
