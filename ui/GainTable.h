#pragma once
// The gains of the six loops in one editable table: one row per axis, columns Kp, Ki, Kd,
// derivative filter, output limit and rate limit. Angular limits are shown in degrees (the
// profile holds radians); gains themselves are unit-free ratios and shown as stored.

#include "core/control/PidGains.h"

#include <QTableWidget>

namespace vgr::ui {

class GainTable : public QTableWidget {
    Q_OBJECT
  public:
    enum Column { Kp = 0, Ki, Kd, DerivativeFilter, OutputLimit, RateLimit, ColumnCount };

    explicit GainTable(QWidget* parent = nullptr);

    void setProfile(const GainProfile& profile);
    GainProfile profile() const;

  signals:
    // The operator changed a value; the whole profile, ready to send to the session.
    void gainsEdited(const vgr::GainProfile& profile);

  private:
    double displayScale(int row, int column) const;
    void onItemChanged(QTableWidgetItem* item);

    GainProfile profile_;
    bool updating_ = false;
};

}  // namespace vgr::ui
