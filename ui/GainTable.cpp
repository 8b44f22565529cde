#include "ui/GainTable.h"

#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QStyledItemDelegate>

#include <cmath>
#include <numbers>

namespace vgr::ui {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Gains such as Ki = 0.001 (the paper's value) need more than the default two decimals.
class GainDelegate : public QStyledItemDelegate {
  public:
    using QStyledItemDelegate::QStyledItemDelegate;
    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&,
                          const QModelIndex&) const override {
        auto* spin = new QDoubleSpinBox(parent);
        spin->setDecimals(5);
        spin->setRange(0.0, 1.0e6);
        spin->setSingleStep(0.01);
        spin->setFrame(false);
        return spin;
    }
    QString displayText(const QVariant& value, const QLocale& locale) const override {
        return locale.toString(value.toDouble(), 'g', 6);
    }
};

}  // namespace

GainTable::GainTable(QWidget* parent) : QTableWidget(kAxisCount, ColumnCount, parent) {
    setHorizontalHeaderLabels(
        {tr("Kp"), tr("Ki"), tr("Kd"), tr("D filter (s)"), tr("Output limit"), tr("Rate limit")});
    const QStringList tips{
        tr("Proportional gain: command per unit of error"),
        tr("Integral gain: removes steady-state error"),
        tr("Derivative gain: damps transients"),
        tr("Time constant of the low-pass filter on the measured derivative, seconds"),
        tr("Largest command: mm/s for x, y, z; deg/s for roll, pitch, yaw; 0 = none"),
        tr("Largest change of the command per second: mm/s² or deg/s²; 0 = none")};
    for (int c = 0; c < ColumnCount; ++c) horizontalHeaderItem(c)->setToolTip(tips[c]);
    QStringList rows;
    for (Axis a : kAllAxes)
        rows << QStringLiteral("%1 (%2)").arg(
            QString::fromLatin1(axisName(a).data(), int(axisName(a).size())),
            isLinear(a) ? tr("mm") : tr("deg"));
    setVerticalHeaderLabels(rows);
    setItemDelegate(new GainDelegate(this));
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    setAlternatingRowColors(true);
    setToolTip(
        tr("Gains of the six loops. Double-click a cell to edit; the change applies to "
           "the running loops at once"));
    for (int r = 0; r < kAxisCount; ++r)
        for (int c = 0; c < ColumnCount; ++c) {
            auto* item = new QTableWidgetItem;
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            setItem(r, c, item);
        }
    connect(this, &QTableWidget::itemChanged, this, &GainTable::onItemChanged);
}

double GainTable::displayScale(int row, int column) const {
    const bool limit = column == OutputLimit || column == RateLimit;
    return limit && !isLinear(kAllAxes[static_cast<size_t>(row)]) ? kRadToDeg : 1.0;
}

void GainTable::setProfile(const GainProfile& profile) {
    profile_ = profile;
    updating_ = true;
    for (int r = 0; r < kAxisCount; ++r) {
        const PidGains& g = profile.axes[static_cast<size_t>(r)];
        const double values[ColumnCount] = {g.kp,          g.ki,       g.kd, g.derivativeFilterS,
                                            g.outputLimit, g.rateLimit};
        for (int c = 0; c < ColumnCount; ++c)
            item(r, c)->setData(Qt::EditRole, values[c] * displayScale(r, c));
    }
    updating_ = false;
}

GainProfile GainTable::profile() const { return profile_; }

void GainTable::onItemChanged(QTableWidgetItem* changed) {
    if (updating_) return;
    const int r = changed->row();
    const int c = changed->column();
    bool ok = false;
    const double shown = changed->data(Qt::EditRole).toDouble(&ok);
    PidGains& g = profile_.axes[static_cast<size_t>(r)];
    double* fields[ColumnCount] = {&g.kp,          &g.ki,       &g.kd, &g.derivativeFilterS,
                                   &g.outputLimit, &g.rateLimit};
    if (!ok || !std::isfinite(shown) || shown < 0.0) {
        // Put the last good value back rather than send a bad gain to a moving robot.
        updating_ = true;
        changed->setData(Qt::EditRole, *fields[c] * displayScale(r, c));
        updating_ = false;
        return;
    }
    *fields[c] = shown / displayScale(r, c);
    emit gainsEdited(profile_);
}

}  // namespace vgr::ui
