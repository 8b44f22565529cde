#pragma once
// Step tests: axis, amplitude (70 mm by default, as in Figure 8) and duration; the live chart;
// a metrics row per completed run (rise time, overshoot, settling time, steady-state error,
// IAE); export of a run as CSV and of the chart as PNG.

#include "core/runtime/OperatorSession.h"

#include <QMap>
#include <QWidget>

#include <memory>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace vgr::ui {

class StepChart;
struct UiSettings;

// Where the measured axis was when the step was applied, relative to the set point before it
// (axis units; 0 for a run without samples). A step measures the loop only when it starts from
// rest there: a run started while the robot still approached its target records that approach
// as well, and its rise and settling times say little about the gains.
double stepStartOffset(const StepRun& run);
// Within 5 % of the step of the old set point.
bool stepStartedAtRest(const StepRun& run);

class StepTestPanel : public QWidget {
    Q_OBJECT
  public:
    explicit StepTestPanel(UiSettings& settings, QWidget* parent = nullptr);

    void showStepRun(const std::shared_ptr<const StepRun>& run);
    StepChart* chart() const { return chart_; }
    QTableWidget* metricsTable() const { return metrics_; }

    Axis axis() const;
    void setAxis(Axis axis);
    double amplitudeDisplay() const;  // mm or degrees
    void setAmplitudeDisplay(double value);
    double durationS() const;
    // The selected run for export: the last completed one when none is selected.
    std::shared_ptr<const StepRun> selectedRun() const;
    Status exportCsv(const QString& path) const;
    bool exportPng(const QString& path);

  public slots:
    void requestRun();  // emits stepTestRequested with the panel's parameters
    void clearRuns();

  signals:
    void stepTestRequested(vgr::Axis axis, double amplitude, double durationS);
    void messageChanged(const QString& text, bool isError);

  private:
    void onAxisChanged();
    void addMetricsRow(const StepRun& run);
    void chooseCsvPath();
    void choosePngPath();

    UiSettings& settings_;
    QComboBox* axis_ = nullptr;
    QDoubleSpinBox* amplitude_ = nullptr;
    QDoubleSpinBox* duration_ = nullptr;
    QPushButton* run_ = nullptr;
    StepChart* chart_ = nullptr;
    QTableWidget* metrics_ = nullptr;
    QMap<int, std::shared_ptr<const StepRun>> completed_;
    std::shared_ptr<const StepRun> shown_;  // the last run drawn, to skip unchanged snapshots
    int maxSeenId_ = 0;
    int clearedUpToId_ = 0;  // Clear hides these runs even though the snapshot still holds one
};

}  // namespace vgr::ui
