#pragma once
// An image with the board's corners drawn on it, as the calibration dialogs show what they see.

#include "core/calibration/BoardDetector.h"

#include <QImage>
#include <QPointF>

#include <optional>

namespace vgr::ui {

// The board's frame projected into the image (pixels): its origin (corner id 0) and the ends of
// its x, y and z axes, each three squares long.
struct BoardAxesPx {
    QPointF origin, x, y, z;
};

// The board's axes from its corners, through the camera `cameraMatrix` and `distortion`
// (cv::solvePnP); nothing when the pose cannot be found or an axis falls behind the camera.
std::optional<BoardAxesPx> boardAxesInImage(const calib::CalibrationBoard& board,
                                            const calib::BoardDetection& detection,
                                            const cv::Mat& cameraMatrix, const cv::Mat& distortion);

// `grey`: 8-bit grey. Found corners are green dots joined in their order, the first one larger;
// the axes, when given, are drawn x red, y green, z blue. A board not found leaves the image as
// it is.
QImage boardPreview(const cv::Mat& grey, const calib::BoardDetection& detection,
                    const std::optional<BoardAxesPx>& axes = std::nullopt);

}  // namespace vgr::ui
