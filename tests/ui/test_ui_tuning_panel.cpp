// The tuning panel: metrics of a completed step run, runs overlaid until cleared, live
// updates of a running test, CSV export in display units, live gain edits, profiles.
#include "ui/AutotunePanel.h"
#include "ui/GainTable.h"
#include "ui/StepChart.h"
#include "ui/StepRunCsv.h"
#include "ui/StepTestPanel.h"
#include "ui/TuningPanel.h"
#include "ui/UiSettings.h"

#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "FakeOperatorSession.h"
#include "ScreenshotDir.h"

#include <cmath>
#include <numbers>

using namespace vgr;
using vgr::ui::GainTable;
using vgr::ui::TuningPanel;

namespace {

SessionSnapshot withStepRun(std::shared_ptr<const StepRun> run) {
    SessionSnapshot s;
    s.stepRun = std::move(run);
    return s;
}

double cellNumber(const QTableWidget* t, int row, int column) {
    return t->item(row, column)->text().section(' ', 0, 0).toDouble();
}

}  // namespace

class TuningPanelTest : public QObject {
    Q_OBJECT
  private:
    ui::UiSettings settings;
    TuningPanel* panel = nullptr;

  private slots:
    void init() {
        settings = {};
        panel = new TuningPanel(settings);
        panel->resize(1500, 420);
        panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(panel));
    }
    void cleanup() { delete panel; }

    void completedRunShowsItsMetrics() {
        // Damping 0.5: a second-order step overshoots by exp(-pi*0.5/sqrt(0.75)) = 16.3 %.
        auto run = test::makeStepRun(1, Axis::X, 70.0, 0.5);
        QVERIFY(run->metrics.valid);
        panel->showSnapshot(withStepRun(run));
        const QTableWidget* m = panel->stepTests()->metricsTable();
        QCOMPARE(m->rowCount(), 1);
        QCOMPARE(m->item(0, 0)->text(), QString("1"));
        QCOMPARE(m->item(0, 1)->text(), QString("x"));
        QCOMPARE(m->item(0, 2)->text(), QString("70.0 mm"));
        QVERIFY(std::abs(cellNumber(m, 0, 4) - 16.3) < 0.3);
        QCOMPARE(cellNumber(m, 0, 3), std::round(run->metrics.riseTimeS * 100) / 100);
        QCOMPARE(cellNumber(m, 0, 5), std::round(run->metrics.settlingTimeS * 100) / 100);
        QVERIFY(run->metrics.riseTimeS > 0.5 && run->metrics.riseTimeS < 1.5);
        QCOMPARE(panel->stepTests()->chart()->pointCount(1), 1201);
        QVERIFY(ui::stepStartedAtRest(*run));
        QVERIFY(m->item(0, 3)->toolTip().isEmpty());
    }

    void runNotStartedAtRestIsFlagged() {
        // As the window recorded it: picked, Run at once, the step applied while the robot was
        // still 18.6 mm short of the target and closing.
        auto run = test::makeStepRun(2, Axis::X, 30.0, 0.7);
        for (auto& sample : run->samples) sample.measured -= 18.6 * std::exp(-2.0 * sample.timeS);
        run->metrics = computeStepMetrics(run->samples, 0.0, 30.0);
        QVERIFY(std::abs(ui::stepStartOffset(*run) + 18.6) < 1e-9);
        QVERIFY(!ui::stepStartedAtRest(*run));
        panel->showSnapshot(withStepRun(run));
        const QTableWidget* m = panel->stepTests()->metricsTable();
        QCOMPARE(m->rowCount(), 1);
        for (int c = 0; c < m->columnCount(); ++c) {
            QVERIFY2(m->item(0, c)->toolTip().contains("-18.6 mm from its set point"),
                     qPrintable(m->item(0, c)->toolTip()));
            QCOMPARE(m->item(0, c)->foreground().color(), QColor(255, 183, 77));
        }
        QVERIFY2(panel->message().contains("not at rest"), qPrintable(panel->message()));
        // Within 5 % of the step still counts as at rest.
        auto nearly = test::makeStepRun(3, Axis::X, 30.0, 0.7);
        for (auto& sample : nearly->samples) sample.measured += 1.4;
        QVERIFY(ui::stepStartedAtRest(*nearly));
    }

    void twoRunsStayOverlaidUntilCleared() {
        panel->showSnapshot(withStepRun(test::makeStepRun(1, Axis::X, 70.0, 0.5)));
        auto second = test::makeStepRun(2, Axis::X, -70.0, 0.8);
        panel->showSnapshot(withStepRun(second));
        QCOMPARE(panel->stepTests()->chart()->runCount(), 2);
        QCOMPARE(panel->stepTests()->metricsTable()->rowCount(), 2);
        QVERIFY(cellNumber(panel->stepTests()->metricsTable(), 1, 4) <
                cellNumber(panel->stepTests()->metricsTable(), 0, 4));
        panel->grab().save(test::screenshotPath("tuning_panel_two_runs.png"));
        panel->stepTests()->clearRuns();
        QCOMPARE(panel->stepTests()->chart()->runCount(), 0);
        QCOMPARE(panel->stepTests()->metricsTable()->rowCount(), 0);
        // The session still reports the last run; Clear must not bring it back.
        panel->showSnapshot(withStepRun(second));
        QCOMPARE(panel->stepTests()->chart()->runCount(), 0);
        panel->showSnapshot(withStepRun(test::makeStepRun(3, Axis::X, 70.0, 0.6)));
        QCOMPARE(panel->stepTests()->chart()->runCount(), 1);
    }

    void setPointIsDashedInItsRunsColour() {
        panel->showSnapshot(withStepRun(test::makeStepRun(1, Axis::X, 70.0, 0.5)));
        panel->showSnapshot(withStepRun(test::makeStepRun(2, Axis::X, -70.0, 0.8)));
        ui::StepChart* chart = panel->stepTests()->chart();
        for (int id : {1, 2}) {
            QCOMPARE(chart->setpointPen(id).style(), Qt::DashLine);
            QCOMPARE(chart->responsePen(id).style(), Qt::SolidLine);
            QCOMPARE(chart->setpointPen(id).color(), chart->responsePen(id).color());
        }
        QVERIFY(chart->setpointPen(1).color() != chart->setpointPen(2).color());

        // On screen: along run 1's set point (70 mm) over the first 0.4 s, where its response
        // is still far below, the run's colour comes and goes: dashes, not a solid line.
        QTest::qWait(50);
        const QImage image = chart->grab().toImage();
        const QColor colour = chart->setpointPen(1).color();
        auto* series = chart->chart()->series().at(0);
        const QPointF from = chart->chart()->mapToPosition(QPointF(0.02, 70.0), series);
        const QPointF to = chart->chart()->mapToPosition(QPointF(0.40, 70.0), series);
        const qreal dpr = image.devicePixelRatio();
        int inColour = 0, transitions = 0, columns = 0;
        bool previous = false;
        for (int x = int(from.x() * dpr); x <= int(to.x() * dpr); ++x, ++columns) {
            bool hit = false;
            for (int dy = -1; dy <= 1; ++dy) {
                const QColor c = image.pixelColor(x, int(std::lround(from.y() * dpr)) + dy);
                hit = hit ||
                      (std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
                           std::abs(c.blue() - colour.blue()) <
                       90);
            }
            inColour += hit;
            if (columns > 0 && hit != previous) ++transitions;
            previous = hit;
        }
        qInfo("set point row: %d of %d columns in the run's colour, %d dash edges", inColour,
              columns, transitions);
        panel->grab().save(test::screenshotPath("tuning_panel_set_point_dashed.png"));
        QVERIFY(columns > 20);
        QVERIFY(inColour > columns / 4);       // drawn in the run's colour...
        QVERIFY(inColour < columns * 9 / 10);  // ...with gaps
        QVERIFY(transitions >= 4);
    }

    void runningRunUpdatesLiveWithoutMetrics() {
        auto full = test::makeStepRun(4, Axis::Z, 70.0, 0.5);
        auto partial = std::make_shared<StepRun>(*full);
        partial->complete = false;
        partial->samples.resize(300);
        panel->showSnapshot(withStepRun(partial));
        QCOMPARE(panel->stepTests()->chart()->pointCount(4), 300);
        QCOMPARE(panel->stepTests()->metricsTable()->rowCount(), 0);
        auto longer = std::make_shared<StepRun>(*partial);
        longer->samples.assign(full->samples.begin(), full->samples.begin() + 600);
        panel->showSnapshot(withStepRun(longer));
        QCOMPARE(panel->stepTests()->chart()->pointCount(4), 600);
        panel->showSnapshot(withStepRun(full));
        QCOMPARE(panel->stepTests()->chart()->runCount(), 1);
        QCOMPARE(panel->stepTests()->metricsTable()->rowCount(), 1);
    }

    void csvExportHoldsTheSamplesInDisplayUnits() {
        auto run = test::makeStepRun(5, Axis::Pitch, 0.1, 0.5);  // 0.1 rad = 5.7296 deg
        panel->showSnapshot(withStepRun(run));
        QTemporaryDir dir;
        const QString path = dir.filePath("run.csv");
        const Status s = panel->stepTests()->exportCsv(path);
        QVERIFY2(s.ok(), s.message().c_str());
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 1202);
        QCOMPARE(lines[0], QString("time_s,setpoint_deg,measured_deg,error_deg"));
        QCOMPARE(lines[1], QString("0.0000,5.7296,0.0000,5.7296"));
        const QStringList last = lines.last().split(',');
        QCOMPARE(last[0], QString("12.0000"));
        QVERIFY(std::abs(last[2].toDouble() -
                         run->samples.back().measured * 180 / std::numbers::pi) < 1e-3);
        const QString png = dir.filePath("chart.png");
        QVERIFY(panel->stepTests()->exportPng(png));
        QVERIFY(QImage(png).width() > 100);
        // A folder that does not exist: a clear message, no crash.
        const Status bad = panel->stepTests()->exportCsv(dir.filePath("missing/run.csv"));
        QVERIFY(!bad.ok());
        QVERIFY(QString::fromStdString(bad.message()).contains("missing/run.csv"));
    }

    void stepRequestUsesTheInternalUnit() {
        QSignalSpy spy(panel, &TuningPanel::stepTestRequested);
        QCOMPARE(panel->stepTests()->amplitudeDisplay(), 70.0);  // Figure 8 default
        panel->stepTests()->requestRun();
        panel->stepTests()->setAxis(Axis::Yaw);
        panel->stepTests()->setAmplitudeDisplay(5.0);
        panel->stepTests()->requestRun();
        QCOMPARE(spy.count(), 2);
        QCOMPARE(spy.at(0).at(0).value<Axis>(), Axis::X);
        QCOMPARE(spy.at(0).at(1).toDouble(), 70.0);
        QCOMPARE(spy.at(0).at(2).toDouble(), 12.0);
        QCOMPARE(spy.at(1).at(0).value<Axis>(), Axis::Yaw);
        QVERIFY(std::abs(spy.at(1).at(1).toDouble() - 5.0 * std::numbers::pi / 180.0) < 1e-12);
    }

    void gainEditsGoOutLiveAndAngularLimitsShowDegrees() {
        GainProfile p;
        p.name = "test";
        p[Axis::Roll].outputLimit = std::numbers::pi / 2;
        panel->setGains(p);
        GainTable* table = panel->gainTable();
        QCOMPARE(table->item(3, GainTable::OutputLimit)->data(Qt::EditRole).toDouble(), 90.0);
        QSignalSpy spy(panel, &TuningPanel::gainsChanged);
        table->item(0, GainTable::Kp)->setData(Qt::EditRole, 0.35);
        QCOMPARE(spy.count(), 1);
        const auto sent = spy.at(0).at(0).value<GainProfile>();
        QCOMPARE(sent[Axis::X].kp, 0.35);
        table->item(3, GainTable::OutputLimit)->setData(Qt::EditRole, 45.0);
        QCOMPARE(spy.count(), 2);
        QVERIFY(std::abs(spy.at(1).at(0).value<GainProfile>()[Axis::Roll].outputLimit -
                         std::numbers::pi / 4) < 1e-12);
        // A negative gain is refused and the last good value put back.
        table->item(1, GainTable::Ki)->setData(Qt::EditRole, -1.0);
        QCOMPARE(spy.count(), 2);
        QCOMPARE(table->item(1, GainTable::Ki)->data(Qt::EditRole).toDouble(), 0.0);
    }

    void paperProfileLoadsAndProfilesRoundTrip() {
        QSignalSpy spy(panel, &TuningPanel::gainsChanged);
        const Status loaded = panel->loadProfile("paper");
        QVERIFY2(loaded.ok(), loaded.message().c_str());
        QCOMPARE(spy.count(), 1);
        const GainProfile paper = panel->gains();
        // The paper's per-sample 0.2 / 0.001 / 0.11 at the profile's rate f, as continuous
        // gains: kp * f, ki * f², kd.
        const double f = paper.rateHz;
        QVERIFY(f > 0.0);
        QVERIFY(std::abs(paper[Axis::X].kp - 0.2 * f) < 1e-12);
        QVERIFY(std::abs(paper[Axis::X].ki - 0.001 * f * f) < 1e-12);
        QCOMPARE(paper[Axis::X].kd, 0.11);
        QTemporaryDir dir;
        const QString path = dir.filePath("mine.json");
        panel->gainTable()->item(2, GainTable::Kd)->setData(Qt::EditRole, 0.25);
        QVERIFY(panel->saveProfile(path).ok());
        auto back = loadGainProfileFile(path.toStdString());
        QVERIFY2(back.ok(), back.error().c_str());
        QCOMPARE(back->name, std::string("mine"));
        QCOMPARE(back.value()[Axis::Z].kd, 0.25);
        QVERIFY(std::abs(back.value()[Axis::X].kp - 0.2 * f) < 1e-12);
        const Status bad = panel->loadProfile(dir.filePath("nope.json"));
        QVERIFY(!bad.ok());
        QVERIFY(panel->message().contains("nope.json"));
    }

    void autotuneProposalIsShownThenApplied() {
        auto run = std::make_shared<AutotuneRun>();
        run->axis = Axis::Y;
        run->progress = 1.0;
        run->complete = true;
        run->ultimateGain = 1.8;
        run->ultimatePeriodS = 2.5;
        run->proposed.kp = 1.08;
        run->proposed.ki = 0.864;
        run->proposed.kd = 0.3375;
        run->predictedStep = test::makeStepRun(9, Axis::Y, 70.0, 0.7)->samples;
        SessionSnapshot s;
        s.autotuneRun = run;
        panel->showSnapshot(s);
        QVERIFY(panel->autotune()->resultText().contains("Ku = 1.8"));
        QVERIFY(panel->autotune()->applyButton()->isEnabled());
        QSignalSpy spy(panel, &TuningPanel::gainsChanged);
        QTest::mouseClick(panel->autotune()->applyButton(), Qt::LeftButton);
        QCOMPARE(spy.count(), 1);
        const auto applied = spy.at(0).at(0).value<GainProfile>();
        QCOMPARE(applied[Axis::Y].kp, 1.08);
        QCOMPARE(applied[Axis::Y].kd, 0.3375);
        QCOMPARE(panel->gainTable()->item(1, GainTable::Kp)->data(Qt::EditRole).toDouble(), 1.08);
        // A failed run offers nothing to apply.
        auto failed = std::make_shared<AutotuneRun>(*run);
        failed->message = "no oscillation within 30 s";
        s.autotuneRun = failed;
        panel->showSnapshot(s);
        QVERIFY(!panel->autotune()->applyButton()->isEnabled());
        QVERIFY(panel->autotune()->resultText().contains("no oscillation"));
    }
};

QTEST_MAIN(TuningPanelTest)
#include "test_ui_tuning_panel.moc"
