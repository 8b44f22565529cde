#pragma once
// The calibration board as the operator describes it: chessboard inner corners (or ChArUco
// squares), the square size and, for a ChArUco board, the marker size.

#include "core/calibration/CalibrationBoard.h"

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QSpinBox;

namespace vgr::ui {

class CalibrationBoardEditor : public QWidget {
    Q_OBJECT
  public:
    explicit CalibrationBoardEditor(QWidget* parent = nullptr);

    calib::CalibrationBoard board() const;
    void setBoard(const calib::CalibrationBoard& board);

  signals:
    void boardChanged();

  private:
    QSpinBox* cols_ = nullptr;
    QSpinBox* rows_ = nullptr;
    QDoubleSpinBox* square_ = nullptr;
    QCheckBox* charuco_ = nullptr;
    QDoubleSpinBox* marker_ = nullptr;
};

}  // namespace vgr::ui
