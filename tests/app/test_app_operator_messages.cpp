// What a new operator reads, on the real window over the simulated cell, with real clicks: a
// click on the bare table is not reported as tracking, and the status bar and the mode bar tell
// the same story; a click on the plate says tracking in both; at the window's default size no
// text is cut and the mode is not said twice. On the simulated clock: on the real-time one a
// loaded machine made the camera stale and the watchdog's fault replaced the messages tested.
#include "ui/ImageView.h"
#include "ui/MainWindow.h"
#include "ui/ModeBar.h"

#include <QTest>

#include "CellWindowFixture.h"
#include "ScreenshotDir.h"
#include "TextFit.h"

using namespace vgr;

namespace {

void clickImagePixel(test::CellWindowFixture& app, QPoint px) {
    ui::ImageView* view = app.window().imageView();
    QTest::mouseClick(view, Qt::LeftButton, {},
                      view->imageToWidget(QPointF(px) + QPointF(0.5, 0.5)).toPoint());
}

QString statusMessage(test::CellWindowFixture& app) { return app.window().hint(); }

// Waits until the status bar no longer says the click is being answered.
QString answeredMessage(test::CellWindowFixture& app) {
    app.waitFor([&](const SessionSnapshot&) { return !statusMessage(app).startsWith("Selecting"); },
                5.0);
    return statusMessage(app);
}

// Where the moving plate is once it is well inside the stereo region (the image's left band has
// no depth: the right camera does not see it), waiting for it to get there.
std::optional<QPoint> plateInView(test::CellWindowFixture& app) {
    std::optional<QPoint> px;
    app.waitFor(
        [&](const SessionSnapshot&) {
            px = app.pixelOf(app.trackTargetInBase());
            return px && px->x() > 120 && px->x() < 520 && px->y() > 60 && px->y() < 420;
        },
        6.0);
    return px && px->x() > 120 && px->x() < 520 ? px : std::nullopt;
}

}  // namespace

class OperatorMessagesTest : public QObject {
    Q_OBJECT
  private slots:
    void clickOnTheBareTableIsNotReportedAsTracking() {
        test::CellWindowFixture app("sim:paper-tracking", true,
                                    test::CellWindowFixture::Clock::Simulated);
        QVERIFY2(app.ok(), app.error().c_str());
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        app.pump(0.2);
        // Where the issue clicked: the untextured table, where stereo measures no depth.
        clickImagePixel(app, QPoint(197, 382));
        QVERIFY2(statusMessage(app).startsWith("Selecting the target at (197, 382)"),
                 qPrintable(statusMessage(app)));
        const QString answer = answeredMessage(app);
        app.pump(0.2);
        app.window().refresh();
        const QString state = app.window().modeBar()->stateText();
        qInfo("status bar: %s\nmode bar: %s", qPrintable(answer), qPrintable(state));
        app.window().grab().save(test::screenshotPath("app_click_on_table.png"));
        QVERIFY2(!answer.contains("tracking", Qt::CaseInsensitive), qPrintable(answer));
        QVERIFY2(answer.startsWith("Nothing selected at (197, 382)"), qPrintable(answer));
        QVERIFY2(state.startsWith(ui::modeLabel(OperatorMode::Idle)), qPrintable(state));
        // Both give the tracker's reason, word for word.
        const QString reason = answer.section(": ", 1);
        QVERIFY2(reason.contains("no valid depth"), qPrintable(reason));
        QVERIFY2(state.contains(reason), qPrintable(state + " / " + reason));
        QCOMPARE(app.session().snapshot()->mode, OperatorMode::Idle);
    }

    void clickOnThePlateSaysTrackingInBothBars() {
        test::CellWindowFixture app("sim:paper-tracking", true,
                                    test::CellWindowFixture::Clock::Simulated);
        QVERIFY2(app.ok(), app.error().c_str());
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        app.pump(0.2);
        const auto px = plateInView(app);
        QVERIFY2(px, "the plate never came into the stereo region");
        clickImagePixel(app, *px);
        const QString answer = answeredMessage(app);
        app.window().refresh();
        const QString state = app.window().modeBar()->stateText();
        qInfo("status bar: %s\nmode bar: %s", qPrintable(answer), qPrintable(state));
        QVERIFY2(answer.endsWith(": tracking"), qPrintable(answer));
        QVERIFY2(state.startsWith(ui::modeLabel(OperatorMode::Tracking)), qPrintable(state));
    }

    void noTextIsCutOrRepeatedAtTheDefaultSize() {
        test::CellWindowFixture app("sim:paper-tracking", true,
                                    test::CellWindowFixture::Clock::Simulated);
        QVERIFY2(app.ok(), app.error().c_str());
        QCOMPARE(app.window().size(), QSize(1500, 920));  // the size the application opens at
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        app.pump(0.3);
        app.window().refresh();
        // Idle: the runtime's "idle: select a target" after the label "Idle" says it once.
        const QString idle = app.window().modeBar()->stateText();
        QVERIFY2(idle.count(QStringLiteral("idle"), Qt::CaseInsensitive) == 1, qPrintable(idle));
        QStringList cut = test::overflowingTexts(&app.window());
        QVERIFY2(cut.isEmpty(), qPrintable(cut.join('\n')));

        // The longest texts an operator meets early: a failed pick's reason in both bars.
        clickImagePixel(app, QPoint(197, 382));
        (void)answeredMessage(app);
        app.pump(0.1);
        app.window().refresh();
        app.window().grab().save(test::screenshotPath("app_default_size_failed_pick.png"));
        cut = test::overflowingTexts(&app.window());
        QVERIFY2(cut.isEmpty(), qPrintable(cut.join('\n')));
        const QString state = app.window().modeBar()->stateText();
        QVERIFY2(state.count(QStringLiteral("idle"), Qt::CaseInsensitive) == 1, qPrintable(state));

        // Tracking: the figures of the status bar are live and the mode is said once.
        const auto px = plateInView(app);
        QVERIFY2(px, "the plate never came into the stereo region");
        clickImagePixel(app, *px);
        (void)answeredMessage(app);
        app.pump(0.5);
        app.window().refresh();
        app.window().grab().save(test::screenshotPath("app_default_size_tracking.png"));
        cut = test::overflowingTexts(&app.window());
        QVERIFY2(cut.isEmpty(), qPrintable(cut.join('\n')));
        const QString tracking = app.window().modeBar()->stateText();
        QVERIFY2(tracking.count(QStringLiteral("tracking"), Qt::CaseInsensitive) == 1,
                 qPrintable(tracking));
    }
};

QTEST_MAIN(OperatorMessagesTest)
#include "test_app_operator_messages.moc"
