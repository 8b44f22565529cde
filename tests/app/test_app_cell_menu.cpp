// Cell → Open, Save and Open recent on the real window and the real-time simulated cell: a cell
// file is opened through the file dialog, a gain is changed in the tuning panel's table, Cell →
// Save writes it into the file, and opening the file again brings the changed gain back.

#include "app/CellFile.h"
#include "app/CellFileSave.h"
#include "app/CellWindowController.h"
#include "ui/CellMenu.h"
#include "ui/GainTable.h"
#include "ui/TuningPanel.h"

#include <QAction>
#include <QFileDialog>
#include <QGuiApplication>
#include <QMenu>
#include <QMenuBar>
#include <QScreen>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include "ModalDialog.h"
#include "ScreenshotDir.h"

using namespace vgr;

namespace {

QAction* actionNamed(QWidget& window, const char* name) {
    return window.findChild<QAction*>(QString::fromLatin1(name));
}

}  // namespace

class TestAppCellMenu : public QObject {
    Q_OBJECT

  private slots:
    void openChangeGainSaveAndReopen() {
        QTemporaryDir dir;
        QSettings store(dir.filePath("vgr-operator.ini"), QSettings::IniFormat);
        // The cell to open: the built-in paper-tracking cell, as a file of the operator's.
        const QString cellPath = dir.filePath("my-cell.json");
        QVERIFY(app::saveCellFile(app::loadCell("paper-tracking").value(), cellPath.toStdString())
                    .ok());

        auto first = app::CellSession::open("sim:paper-tracking", app::AppOptions{});
        QVERIFY2(first.ok(), first.error().c_str());
        ui::MainWindow window(first.value()->session(), store, {"cell:paper-tracking"});
        QStringList warnings;
        app::CellWindowController controller(window, std::move(first).value(), app::AppOptions{},
                                             [&](const QString& w) { warnings << w; });
        window.resize(1500, 920);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.cellMenu()->currentFile().isEmpty());  // a bare driver has no file

        // Cell → Open: the file dialog, as the operator uses it.
        test::whenDialogOpens<QFileDialog>(&window, [&](QFileDialog& d) {
            d.selectFile(cellPath);
            static_cast<QDialog&>(d).accept();
        });
        actionNamed(window, "OpenCellAction")->trigger();
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join('\n')));
        QCOMPARE(QString::fromStdString(controller.cell()->uri()), "cell:" + cellPath);
        QCOMPARE(window.cellMenu()->currentFile(), cellPath);
        QCOMPARE(QString::fromStdString(controller.cell()->cellFile().name),
                 QString("paper-tracking"));
        QCOMPARE(store.value("cell/recentFiles").toStringList(), QStringList{cellPath});
        QCOMPARE(store.value("cell/driverUri").toString(), "cell:" + cellPath);  // next start
        QCOMPARE(window.cellMenu()->recentMenu()->actions().size(), 1);

        // A gain changed in the table reaches the running loops.
        auto* table = window.tuningPanel()->findChild<ui::GainTable*>();
        QVERIFY(table);
        const double before = controller.cell()->session().gains()[Axis::Y].kp;
        QVERIFY(std::abs(before - 2.5) > 0.1);
        table->item(static_cast<int>(Axis::Y), ui::GainTable::Kp)->setText("2.5");
        QTRY_COMPARE(controller.cell()->session().gains()[Axis::Y].kp, 2.5);

        // Cell → Save: into the file it came from, atomically.
        actionNamed(window, "SaveCellAction")->trigger();
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join('\n')));
        const auto saved = app::loadCellFile(cellPath.toStdString());
        QVERIFY2(saved.ok(), saved.error().c_str());
        QVERIFY(saved->gains);
        QCOMPARE((*saved->gains)[Axis::Y].kp, 2.5);
        QCOMPARE((*saved->gains)[Axis::X].kp, controller.cell()->session().gains()[Axis::X].kp);
        QVERIFY(saved->perception && saved->motionLimits && saved->watchdog);
        QCOMPARE(saved->motionLimits->maxLinearSpeed, 900.0);
        QVERIFY(QDir(dir.path()).entryList({"my-cell.json*"}, QDir::Files).size() == 1);

        // Another cell, then the saved one again from Open recent: the gain comes back.
        QVERIFY(controller.openUri("cell:contour-car"));
        QVERIFY(window.cellMenu()->currentFile().isEmpty());  // built-in: Save asks for a name
        QVERIFY(std::abs(controller.cell()->session().gains()[Axis::Y].kp - 2.5) > 0.1);
        window.cellMenu()->recentMenu()->actions().first()->trigger();
        QCOMPARE(QString::fromStdString(controller.cell()->uri()), "cell:" + cellPath);
        QCOMPARE(controller.cell()->session().gains()[Axis::Y].kp, 2.5);
        QTRY_COMPARE(table->profile()[Axis::Y].kp, 2.5);

        // The Cell menu, open over the window, for the record.
        QMenu* cellMenu = window.menuBar()->findChild<QMenu*>("CellMenu");
        QVERIFY(cellMenu);
        window.menuBar()->setActiveAction(cellMenu->menuAction());
        QTRY_VERIFY(cellMenu->isVisible());
        QTest::qWait(300);
        const QPixmap shot = QGuiApplication::primaryScreen()->grabWindow(0);
        QVERIFY(shot.save(test::screenshotPath("app_cell_menu.png")));
        cellMenu->hide();
    }

    void aBadCellFileIsReportedAndTheOldCellStays() {
        QTemporaryDir dir;
        QSettings store(dir.filePath("vgr-operator.ini"), QSettings::IniFormat);
        const QString bad = dir.filePath("bad.json");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"name": "bad", "camera": {"uri": "sim:paper-tracking"}})");
        f.close();
        auto first = app::CellSession::open("cell:paper-tracking", app::AppOptions{});
        QVERIFY2(first.ok(), first.error().c_str());
        ui::MainWindow window(first.value()->session(), store, {"cell:paper-tracking"});
        QStringList warnings;
        app::CellWindowController controller(window, std::move(first).value(), app::AppOptions{},
                                             [&](const QString& w) { warnings << w; });
        window.cellMenu()->open(bad);
        QCOMPARE(warnings, QStringList{bad + ": robot: missing required field"});
        QCOMPARE(QString::fromStdString(controller.cell()->uri()), QString("cell:paper-tracking"));
    }
};

QTEST_MAIN(TestAppCellMenu)
#include "test_app_cell_menu.moc"
