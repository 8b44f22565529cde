// Driver selection: asked on a first start, remembered in QSettings between runs, asked again
// on request; a typed URI overrides the list.

#include "ui/DriverDialog.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "ModalDialog.h"

#include <functional>

using namespace vgr::ui;

namespace {

const QStringList kUris{"sim:paper-tracking", "sim:contour-car", "playback:recordings/run1"};

void whenDialogOpens(QObject* guard, const std::function<void(DriverDialog&)>& act) {
    vgr::test::whenDialogOpens<DriverDialog>(guard, act);
}

void pickRow(DriverDialog& dialog, int row) {
    dialog.findChild<QListWidget*>()->setCurrentRow(row);
    dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
}

}  // namespace

class DriverDialogTest : public QObject {
    Q_OBJECT
  private slots:
    void firstStartAsksThenTheChoiceIsRemembered() {
        QTemporaryDir dir;
        QObject guard;
        {
            QSettings store(dir.filePath("first.ini"), QSettings::IniFormat);
            bool asked = false;
            QObject firstGuard;
            whenDialogOpens(&firstGuard, [&](DriverDialog& d) {
                asked = true;
                pickRow(d, 1);
            });
            const auto chosen = chooseDriverAtStartup(store, kUris, false);
            QVERIFY(asked);
            QCOMPARE(chosen.value_or("none"), QString("sim:contour-car"));
        }
        // The next run (a new QSettings on the same file): no dialog, the same cell.
        QSettings store(dir.filePath("first.ini"), QSettings::IniFormat);
        bool asked = false;
        whenDialogOpens(&guard, [&](DriverDialog& d) {
            asked = true;
            d.reject();
        });
        QCOMPARE(chooseDriverAtStartup(store, kUris, false).value_or("none"),
                 QString("sim:contour-car"));
        QVERIFY(!asked);
    }

    void askingAgainOffersTheRememberedCellAndCancelKeepsIt() {
        QTemporaryDir dir;
        QSettings store(dir.filePath("again.ini"), QSettings::IniFormat);
        store.setValue("cell/driverUri", "sim:contour-car");
        QString offered;
        QObject guard;
        whenDialogOpens(&guard, [&](DriverDialog& d) {
            offered = d.selectedUri();
            d.reject();
        });
        QVERIFY(!chooseDriverAtStartup(store, kUris, true).has_value());
        QCOMPARE(offered, QString("sim:contour-car"));
        QCOMPARE(store.value("cell/driverUri").toString(), QString("sim:contour-car"));
    }

    void aTypedUriOverridesTheList() {
        DriverDialog dialog(kUris, "sim:paper-tracking");
        QCOMPARE(dialog.selectedUri(), QString("sim:paper-tracking"));
        dialog.findChild<QLineEdit*>()->setText("  sim:/scenes/my-cell.json ");
        QCOMPARE(dialog.selectedUri(), QString("sim:/scenes/my-cell.json"));
        // A remembered URI that the list does not offer comes back in the text field.
        DriverDialog remembered(kUris, "egm:192.168.125.1:6510");
        QCOMPARE(remembered.selectedUri(), QString("egm:192.168.125.1:6510"));
    }

    void recordingBrowsesForAFolderAndFillsThePlaybackUri() {
        QTemporaryDir recording;
        DriverDialog dialog(kUris, "sim:paper-tracking");
        QStringList starts;
        QString answer = recording.path();
        dialog.setDirectoryChooser(
            [&](QWidget* parent, const QString& title, const QString& start) {
                if (parent != &dialog || title.isEmpty()) return QString();
                starts << start;
                return answer;
            });
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        auto* browse = dialog.findChild<QPushButton*>("BrowseRecording");
        QVERIFY(browse != nullptr);
        QVERIFY(browse->isVisible());
        QTest::mouseClick(browse, Qt::LeftButton);
        QCOMPARE(dialog.selectedUri(), "playback:" + recording.path());
        QCOMPARE(dialog.findChild<QLineEdit*>()->text(), "playback:" + recording.path());
        // Again: it starts at the chosen folder; a cancelled choice keeps the URI.
        answer.clear();
        QTest::mouseClick(browse, Qt::LeftButton);
        QCOMPARE(starts, QStringList({QString(), recording.path()}));
        QCOMPARE(dialog.selectedUri(), "playback:" + recording.path());
        QVERIFY(dialog.findChild<QLabel*>() != nullptr);
    }

    void urisAreDescribedForPeople() {
        QCOMPARE(describeDriverUri("sim:paper-tracking"),
                 QString("Simulated cell — scene paper-tracking"));
        QCOMPARE(describeDriverUri("sim:"), QString("Simulated cell — default scene"));
        QCOMPARE(describeDriverUri("playback:recordings/run1"),
                 QString("Playback of recording recordings/run1"));
        QCOMPARE(describeDriverUri("unknown-thing"), QString("unknown-thing"));
    }
};

QTEST_MAIN(DriverDialogTest)
#include "test_ui_driver_dialog.moc"
