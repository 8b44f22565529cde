// A step test from the tuning panel of the real window on the simulated cell (simulated clock): the
// "Run step" button starts it, the run completes, and its metrics appear in the panel's table.
#include "ui/ImageView.h"
#include "ui/ModeBar.h"
#include "ui/StepTestPanel.h"
#include "ui/TuningPanel.h"

#include <QDoubleSpinBox>
#include <QPushButton>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>

#include "CellWindowFixture.h"
#include "ScreenshotDir.h"

#include <algorithm>

using namespace vgr;

class AppStepTest : public QObject {
    Q_OBJECT
  private slots:
    void stepTestFromTheTuningPanelCompletesWithMetrics() {
        test::CellWindowFixture app("sim:paper-tracking", true,
                                    test::CellWindowFixture::Clock::Simulated);
        QVERIFY2(app.ok(), app.error().c_str());
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        // The operator clicks an image the window shows: its refresh may trail the first frame,
        // and a click on an empty view selects nothing.
        for (int i = 0; i < 100 && app.window().imageView()->image().isNull(); ++i) app.pump(0.05);
        QVERIFY(!app.window().imageView()->image().isNull());
        // The operator picks the static step target first (without starting tracking): the
        // step is applied to the loop that holds the camera over it.
        app.window().modeBar()->setStartOnSelect(false);
        const std::string stepTarget = app.cell().scene().defaults.stepTarget;
        QVERIFY2(!stepTarget.empty(), "the paper scene names no step target");
        const auto px = app.pixelOf(app.objectInBase(stepTarget));
        QVERIFY(px.has_value());
        ui::ImageView* view = app.window().imageView();
        QTest::mouseClick(view, Qt::LeftButton, {}, view->imageToWidget(QPointF(*px)).toPoint());
        app.pump(0.5);
        app.window().sideTabs()->setCurrentWidget(app.window().tuningPanel());
        ui::StepTestPanel& panel = *app.window().tuningPanel()->stepTests();
        panel.setAxis(Axis::X);
        panel.setAmplitudeDisplay(30.0);
        QDoubleSpinBox* duration = nullptr;
        for (auto* box : panel.findChildren<QDoubleSpinBox*>())
            if (box->suffix().trimmed() == "s") duration = box;
        QVERIFY(duration != nullptr);
        duration->setValue(4.0);  // keeps the test short; x settles in ~1 s with the default gains
        QPushButton* run = nullptr;
        for (auto* button : panel.findChildren<QPushButton*>())
            if (button->text() == QObject::tr("Run step")) run = button;
        QVERIFY(run != nullptr);
        const int rowsBefore = panel.metricsTable()->rowCount();
        QTest::mouseClick(run, Qt::LeftButton);

        const auto done = app.waitFor(
            [](const SessionSnapshot& s) { return s.stepRun && s.stepRun->complete; }, 12.0);
        QVERIFY2(done && done->stepRun && done->stepRun->complete,
                 done ? qPrintable(
                            QStringLiteral("not complete: %1: %2, %3 samples; tracker: %4")
                                .arg(toString(done->mode), QString::fromStdString(done->statusText))
                                .arg(done->stepRun ? int(done->stepRun->samples.size()) : -1)
                                .arg(done->observation
                                         ? QString::fromStdString(done->observation->reason)
                                         : QStringLiteral("no observation")))
                      : "no snapshot");
        app.pump(0.2);  // the window shows the completed run on its next refresh
        const StepRun& r = *done->stepRun;
        const double sceneFps = app.cell().scene().camera.fps;
        qInfo(
            "step x 30 mm: rise %.3f s, overshoot %.1f %%, settling %.3f s; %zu samples in %.1f s",
            r.metrics.riseTimeS, r.metrics.overshootPct, r.metrics.settlingTimeS, r.samples.size(),
            r.durationS);
        QCOMPARE(r.axis, Axis::X);
        QCOMPARE(r.amplitude, 30.0);
        // One sample per measured frame of the recording, on the simulated clock: 120 of the
        // 120 frames of 4 s at 30 fps in two runs at load 8.
        QVERIFY2(double(r.samples.size()) >= 0.95 * r.durationS * sceneFps,
                 qPrintable(QString("%1 samples").arg(r.samples.size())));
        QVERIFY(double(r.samples.size()) <= r.durationS * sceneFps + 2.0);
        // The rise: 1.04-1.07 s in two runs (the step starts while the robot still closes on its
        // target, see below).
        QVERIFY(r.metrics.riseTimeS > 0.0);
        QVERIFY(r.metrics.riseTimeS < 1.3);

        QTableWidget* table = panel.metricsTable();
        QCOMPARE(table->rowCount(), rowsBefore + 1);
        // The row shows this run's numbers as the operator reads them.
        QStringList cells;
        for (int c = 0; c < table->columnCount(); ++c)
            cells << (table->item(rowsBefore, c) ? table->item(rowsBefore, c)->text() : QString());
        qInfo("metrics row: %s", qPrintable(cells.join(" | ")));
        QVERIFY(cells.join(" ").contains(QString::number(r.metrics.riseTimeS, 'f', 2)));
        // Run right after the pick, the step is applied after the runtime's 1 s settle while
        // the robot still closes on the target (16-19 mm short in x seen): the row says so,
        // as it must whenever a run does not start at rest.
        qInfo("the step started %.1f mm from its set point", ui::stepStartOffset(r));
        const bool flagged = table->item(rowsBefore, 3)->toolTip().contains("not at rest");
        QCOMPARE(flagged, !ui::stepStartedAtRest(r));
        app.window().grab().save(test::screenshotPath("app_step_test.png"));
    }
};

QTEST_MAIN(AppStepTest)
#include "test_app_step.moc"
