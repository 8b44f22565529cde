#pragma once
// How well the kept samples cover what a calibration needs: one bar each for where the board is
// across the image (X) and down it (Y), how much of it it fills (size) and how far it is tilted
// (skew), as ROS camera_calibration shows them. A full bar turns green.

#include <QWidget>

#include <array>

class QProgressBar;

namespace vgr::ui {

class CoverageBars : public QWidget {
    Q_OBJECT
  public:
    explicit CoverageBars(QWidget* parent = nullptr);

    void setProgress(const std::array<double, 4>& progress);  // 0..1 each
    std::array<int, 4> percent() const;

  private:
    std::array<QProgressBar*, 4> bars_{};
};

}  // namespace vgr::ui
