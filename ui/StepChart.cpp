#include "ui/StepChart.h"

#include "ui/StepRunCsv.h"

#include <QChart>
#include <QLineSeries>
#include <QValueAxis>

#include <algorithm>
#include <limits>

namespace vgr::ui {
namespace {

const QColor kRunColours[] = {QColor(255, 105, 180), QColor(255, 179, 71),  QColor(119, 221, 119),
                              QColor(173, 216, 255), QColor(255, 120, 100), QColor(200, 160, 255)};

QList<QPointF> toPoints(const std::vector<ResponseSample>& samples, double scale, bool setpoint) {
    QList<QPointF> points;
    points.reserve(static_cast<qsizetype>(samples.size()));
    for (const ResponseSample& s : samples)
        points.append(QPointF(s.timeS, (setpoint ? s.setpoint : s.measured) * scale));
    return points;
}

}  // namespace

// The chart is given to QChartView's constructor: QChartView(parent) makes a default chart of
// its own, and setChart() releases the chart it replaces without deleting it (a whole QChart,
// its legend and axes leaked per StepChart; LeakSanitizer found it).
StepChart::StepChart(QWidget* parent) : QChartView(new QChart, parent) {
    QChart* chart = this->chart();
    chart->setTheme(QChart::ChartThemeDark);
    chart->setBackgroundBrush(QColor(32, 34, 37));
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->legend()->setAlignment(Qt::AlignTop);
    time_ = new QValueAxis;
    time_->setTitleText(tr("time since step (s)"));
    time_->setLabelFormat("%.1f");
    value_ = new QValueAxis;
    value_->setTitleText(tr("mm"));
    value_->setLabelFormat("%.0f");
    chart->addAxis(time_, Qt::AlignBottom);
    chart->addAxis(value_, Qt::AlignLeft);
    rescale();
    setRenderHint(QPainter::Antialiasing);
    setToolTip(
        tr("Set point (dashed) and measured response of step tests. Earlier runs stay "
           "until Clear"));
}

QLineSeries* StepChart::addSeries(const QString& name, const QColor& color, Qt::PenStyle style,
                                  qreal width) {
    auto* s = new QLineSeries;
    s->setName(name);
    // The pen after addSeries: adding a series applies the chart theme's next colour and a
    // solid pen to it, which made a run's set point and response look alike.
    chart()->addSeries(s);
    s->setPen(QPen(color, width, style));
    s->attachAxis(time_);
    s->attachAxis(value_);
    return s;
}

void StepChart::showRun(const StepRun& run) {
    const double k = displayScale(run.axis);
    auto it = runs_.find(run.id);
    if (it == runs_.end()) {
        const QColor c = kRunColours[colourIndex_++ % std::size(kRunColours)];
        const QString axis =
            QString::fromLatin1(axisName(run.axis).data(), int(axisName(run.axis).size()));
        RunSeries series;
        // Dashed in the run's own colour: which set point belongs to which response.
        series.setpoint =
            addSeries(tr("#%1 %2 set point").arg(run.id).arg(axis), c, Qt::DashLine, 1.5);
        series.response =
            addSeries(tr("#%1 %2 response").arg(run.id).arg(axis), c, Qt::SolidLine, 2.0);
        it = runs_.insert(run.id, series);
    }
    it->setpoint->replace(toPoints(run.samples, k, true));
    it->response->replace(toPoints(run.samples, k, false));
    value_->setTitleText(displayUnit(run.axis));
    rescale();
}

void StepChart::showPredicted(Axis axis, const std::vector<ResponseSample>& samples) {
    if (!predicted_)
        predicted_ =
            addSeries(tr("predicted (auto-tune)"), QColor(240, 240, 240), Qt::DotLine, 2.0);
    predicted_->replace(toPoints(samples, displayScale(axis), false));
    rescale();
}

void StepChart::clearPredicted() {
    if (!predicted_) return;
    chart()->removeSeries(predicted_);
    delete predicted_;
    predicted_ = nullptr;
    rescale();
}

void StepChart::clearRuns() {
    for (const RunSeries& s : std::as_const(runs_)) {
        chart()->removeSeries(s.setpoint);
        chart()->removeSeries(s.response);
        delete s.setpoint;
        delete s.response;
    }
    runs_.clear();
    colourIndex_ = 0;
    rescale();
}

int StepChart::pointCount(int runId) const {
    const auto it = runs_.find(runId);
    return it == runs_.end() ? -1 : static_cast<int>(it->response->count());
}

QPen StepChart::setpointPen(int runId) const {
    const auto it = runs_.find(runId);
    return it == runs_.end() ? QPen(Qt::NoPen) : it->setpoint->pen();
}

QPen StepChart::responsePen(int runId) const {
    const auto it = runs_.find(runId);
    return it == runs_.end() ? QPen(Qt::NoPen) : it->response->pen();
}

void StepChart::rescale() {
    // An empty chart shows the span of a default step test.
    double tMax = chart()->series().isEmpty() ? 12.0 : 1.0;
    double vMin = std::numeric_limits<double>::max();
    double vMax = std::numeric_limits<double>::lowest();
    for (QAbstractSeries* abstract : chart()->series()) {
        const auto* s = static_cast<QLineSeries*>(abstract);
        for (const QPointF& p : s->points()) {
            tMax = std::max(tMax, p.x());
            vMin = std::min(vMin, p.y());
            vMax = std::max(vMax, p.y());
        }
    }
    if (vMin > vMax) {
        vMin = -10.0;
        vMax = 80.0;
    }
    const double margin = std::max(1.0, 0.08 * (vMax - vMin));
    time_->setRange(0.0, tMax);
    value_->setRange(vMin - margin, vMax + margin);
    value_->applyNiceNumbers();
}

bool StepChart::savePng(const QString& path) { return grab().save(path, "PNG"); }

}  // namespace vgr::ui
