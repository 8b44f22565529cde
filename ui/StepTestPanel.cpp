#include "ui/StepTestPanel.h"

#include "ui/StepChart.h"
#include "ui/StepRunCsv.h"
#include "ui/UiSettings.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace vgr::ui {
namespace {

QString axisText(Axis a) {
    return QString::fromLatin1(axisName(a).data(), int(axisName(a).size()));
}

const QColor kNotAtRestAmber(255, 183, 77);

}  // namespace

double stepStartOffset(const StepRun& run) {
    if (run.samples.empty()) return 0.0;
    const ResponseSample& first = run.samples.front();
    return first.measured - (first.setpoint - run.amplitude);
}

bool stepStartedAtRest(const StepRun& run) {
    return std::abs(stepStartOffset(run)) <= 0.05 * std::abs(run.amplitude);
}

StepTestPanel::StepTestPanel(UiSettings& settings, QWidget* parent)
    : QWidget(parent), settings_(settings) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    auto* controls = new QHBoxLayout;
    axis_ = new QComboBox(this);
    for (Axis a : kAllAxes) axis_->addItem(axisText(a), static_cast<int>(a));
    axis_->setToolTip(tr("The axis that gets the step; the other five are held"));
    amplitude_ = new QDoubleSpinBox(this);
    amplitude_->setRange(-500.0, 500.0);
    amplitude_->setDecimals(1);
    amplitude_->setToolTip(tr("Size of the step: mm for x, y, z; degrees for roll, pitch, yaw"));
    duration_ = new QDoubleSpinBox(this);
    duration_->setRange(1.0, 120.0);
    duration_->setDecimals(1);
    duration_->setSuffix(tr(" s"));
    duration_->setValue(settings_.stepDurationS);
    duration_->setToolTip(tr("How long the response is recorded after the step"));
    run_ = new QPushButton(tr("Run step"), this);
    run_->setToolTip(tr("Run the step test on the connected robot"));
    auto* clear = new QPushButton(tr("Clear"), this);
    clear->setToolTip(tr("Remove all runs from the chart and the table"));
    auto* csv = new QPushButton(tr("CSV…"), this);
    csv->setToolTip(tr("Save the selected run (or the last one) as CSV"));
    auto* png = new QPushButton(tr("PNG…"), this);
    png->setToolTip(tr("Save the chart as a PNG image"));
    controls->addWidget(new QLabel(tr("Axis"), this));
    controls->addWidget(axis_);
    controls->addWidget(new QLabel(tr("Step"), this));
    controls->addWidget(amplitude_);
    controls->addWidget(new QLabel(tr("for"), this));
    controls->addWidget(duration_);
    controls->addWidget(run_);
    controls->addStretch(1);
    controls->addWidget(clear);
    controls->addWidget(csv);
    controls->addWidget(png);
    layout->addLayout(controls);

    chart_ = new StepChart(this);
    chart_->setMinimumHeight(180);
    layout->addWidget(chart_, 1);

    metrics_ = new QTableWidget(0, 8, this);
    metrics_->setHorizontalHeaderLabels({tr("Run"), tr("Axis"), tr("Step"), tr("Rise (s)"),
                                         tr("Overshoot (%)"), tr("Settling (s)"), tr("SS error"),
                                         tr("IAE")});
    // Each column as wide as its header and values (equal shares cut "Overshoot (%)" short on
    // a narrow panel); the last one takes what is left.
    metrics_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    metrics_->horizontalHeader()->setStretchLastSection(true);
    metrics_->verticalHeader()->hide();
    metrics_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    metrics_->setSelectionBehavior(QAbstractItemView::SelectRows);
    metrics_->setSelectionMode(QAbstractItemView::SingleSelection);
    metrics_->setMaximumHeight(120);
    metrics_->setToolTip(
        tr("Metrics of completed runs: rise time 10–90 %, overshoot beyond the "
           "set point, settling into a 2 % band, steady-state error over the "
           "last 10 % of the record, integral of absolute error"));
    layout->addWidget(metrics_);

    connect(axis_, &QComboBox::currentIndexChanged, this, &StepTestPanel::onAxisChanged);
    connect(run_, &QPushButton::clicked, this, &StepTestPanel::requestRun);
    connect(clear, &QPushButton::clicked, this, &StepTestPanel::clearRuns);
    connect(csv, &QPushButton::clicked, this, &StepTestPanel::chooseCsvPath);
    connect(png, &QPushButton::clicked, this, &StepTestPanel::choosePngPath);
    connect(duration_, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { settings_.stepDurationS = v; });
    connect(amplitude_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        (isLinear(axis()) ? settings_.stepAmplitudeMm : settings_.stepAmplitudeDeg) = v;
    });
    onAxisChanged();
}

Axis StepTestPanel::axis() const { return static_cast<Axis>(axis_->currentData().toInt()); }
void StepTestPanel::setAxis(Axis a) { axis_->setCurrentIndex(static_cast<int>(a)); }
double StepTestPanel::amplitudeDisplay() const { return amplitude_->value(); }
void StepTestPanel::setAmplitudeDisplay(double v) { amplitude_->setValue(v); }
double StepTestPanel::durationS() const { return duration_->value(); }

void StepTestPanel::onAxisChanged() {
    const bool linear = isLinear(axis());
    const QSignalBlocker block(amplitude_);
    amplitude_->setSuffix(linear ? tr(" mm") : tr(" °"));
    amplitude_->setRange(linear ? -500.0 : -90.0, linear ? 500.0 : 90.0);
    amplitude_->setValue(linear ? settings_.stepAmplitudeMm : settings_.stepAmplitudeDeg);
}

void StepTestPanel::requestRun() {
    const Axis a = axis();
    if (amplitude_->value() == 0.0) {
        emit messageChanged(tr("A step of 0 measures nothing: set an amplitude"), true);
        return;
    }
    emit stepTestRequested(a, amplitude_->value() / displayScale(a), duration_->value());
}

void StepTestPanel::showStepRun(const std::shared_ptr<const StepRun>& run) {
    if (!run || run == shown_ || run->id <= clearedUpToId_) return;
    shown_ = run;  // snapshots share the run object until it changes
    maxSeenId_ = std::max(maxSeenId_, run->id);
    chart_->showRun(*run);
    if (run->complete && !completed_.contains(run->id)) {
        completed_.insert(run->id, run);
        addMetricsRow(*run);
    }
}

void StepTestPanel::addMetricsRow(const StepRun& run) {
    const int row = metrics_->rowCount();
    metrics_->insertRow(row);
    const double k = displayScale(run.axis);
    const QString u = displayUnit(run.axis);
    const StepMetrics& m = run.metrics;
    auto number = [](double v, int decimals) { return QString::number(v, 'f', decimals); };
    QStringList cells{QString::number(run.id), axisText(run.axis),
                      QStringLiteral("%1 %2").arg(number(run.amplitude * k, 1), u)};
    if (m.valid) {
        cells << number(m.riseTimeS, 2) << number(m.overshootPct, 1) << number(m.settlingTimeS, 2)
              << QStringLiteral("%1 %2").arg(number(m.steadyStateError * k, 2), u)
              << number(m.iae * k, 1);
    } else {
        cells << tr("no rise") << QString() << QString() << QString() << QString();
    }
    const bool atRest = stepStartedAtRest(run);
    const QString notAtRest =
        tr("Run %1 started %2 %3 from its set point: the robot was not at rest, so these "
           "figures include its approach. Track the target until it is centred, then run the "
           "step again.")
            .arg(run.id)
            .arg(number(stepStartOffset(run) * k, 1), u);
    for (int c = 0; c < cells.size(); ++c) {
        auto* item = new QTableWidgetItem(cells[c]);
        item->setData(Qt::UserRole, run.id);
        item->setTextAlignment(Qt::AlignCenter);
        if (!m.valid && c == 3)
            item->setToolTip(tr("The response never passed 10 % and 90 % of the step"));
        if (!atRest) {
            item->setForeground(kNotAtRestAmber);
            item->setToolTip(notAtRest);
        }
        metrics_->setItem(row, c, item);
    }
    if (!atRest) emit messageChanged(notAtRest, true);
}

void StepTestPanel::clearRuns() {
    chart_->clearRuns();
    chart_->clearPredicted();
    completed_.clear();
    metrics_->setRowCount(0);
    shown_.reset();
    clearedUpToId_ = maxSeenId_;
}

std::shared_ptr<const StepRun> StepTestPanel::selectedRun() const {
    const auto rows = metrics_->selectionModel()->selectedRows();
    if (!rows.isEmpty()) {
        const int id = metrics_->item(rows.first().row(), 0)->data(Qt::UserRole).toInt();
        if (completed_.contains(id)) return completed_.value(id);
    }
    if (!completed_.isEmpty()) return completed_.last();
    return shown_;
}

Status StepTestPanel::exportCsv(const QString& path) const {
    const auto run = selectedRun();
    if (!run) return Status::failure(tr("No step run to export yet").toStdString());
    return writeStepRunCsv(*run, path);
}

bool StepTestPanel::exportPng(const QString& path) { return chart_->savePng(path); }

void StepTestPanel::chooseCsvPath() {
    const auto run = selectedRun();
    if (!run) {
        emit messageChanged(tr("No step run to export yet"), true);
        return;
    }
    const QString suggested =
        QDir(settings_.exportFolder)
            .filePath(QStringLiteral("step-%1-%2.csv").arg(run->id).arg(axisText(run->axis)));
    const QString path = QFileDialog::getSaveFileName(this, tr("Export step run"), suggested,
                                                      tr("CSV files (*.csv)"));
    if (path.isEmpty()) return;
    settings_.exportFolder = QFileInfo(path).absolutePath();
    const Status s = exportCsv(path);
    emit messageChanged(s ? tr("Saved %1").arg(path) : QString::fromStdString(s.message()), !s);
}

void StepTestPanel::choosePngPath() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save chart"), QDir(settings_.exportFolder).filePath("step-chart.png"),
        tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    settings_.exportFolder = QFileInfo(path).absolutePath();
    const bool ok = exportPng(path);
    emit messageChanged(ok ? tr("Saved %1").arg(path) : tr("Could not write %1").arg(path), !ok);
}

}  // namespace vgr::ui
