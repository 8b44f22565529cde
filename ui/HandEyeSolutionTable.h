#pragma once
// OpenCV's five hand-eye methods side by side: the AX = XB mismatch (mm, degrees, and both as a
// displacement at the board) and the board corners reprojected through the whole chain (px).
// The best is selected; selecting another row chooses that method (a failed one cannot be).

#include "core/calibration/HandEyeCalibrator.h"

#include <QTableWidget>

namespace vgr::ui {

class HandEyeSolutionTable : public QTableWidget {
    Q_OBJECT
  public:
    explicit HandEyeSolutionTable(QWidget* parent = nullptr);

    void setResult(const calib::HandEyeResult& result);
    void clearResult();

  signals:
    void methodChosen(calib::HandEyeMethod method);

  private:
    bool filling_ = false;
};

}  // namespace vgr::ui
