#pragma once
// Set point and response of step tests against time, like Figure 8 of the paper. Earlier runs
// stay overlaid (one colour per run) until cleared; a predicted response (from auto-tune) is
// drawn dashed.

#include "core/runtime/OperatorSession.h"

#include <QChartView>
#include <QMap>
#include <QPen>

class QLineSeries;
class QValueAxis;

namespace vgr::ui {

class StepChart : public QChartView {
    Q_OBJECT
  public:
    explicit StepChart(QWidget* parent = nullptr);

    // Adds the run, or updates its curves when a run with this id is already shown.
    void showRun(const StepRun& run);
    void showPredicted(Axis axis, const std::vector<ResponseSample>& samples);
    void clearPredicted();
    void clearRuns();
    int runCount() const { return static_cast<int>(runs_.size()); }
    int pointCount(int runId) const;  // response points drawn for a run; -1 when not shown
    // The pens a run is drawn with (set point, response); Qt::NoPen when it is not shown.
    QPen setpointPen(int runId) const;
    QPen responsePen(int runId) const;
    bool savePng(const QString& path);

  private:
    struct RunSeries {
        QLineSeries* setpoint = nullptr;
        QLineSeries* response = nullptr;
    };
    QLineSeries* addSeries(const QString& name, const QColor& color, Qt::PenStyle style,
                           qreal width);
    void rescale();

    QValueAxis* time_ = nullptr;
    QValueAxis* value_ = nullptr;
    QMap<int, RunSeries> runs_;
    QLineSeries* predicted_ = nullptr;
    int colourIndex_ = 0;
};

}  // namespace vgr::ui
