#pragma once
// An image with the board's corners drawn on it, as the calibration dialogs show what they see.

#include "core/calibration/BoardDetector.h"

#include <QImage>

namespace vgr::ui {

// `grey`: 8-bit grey. Found corners are green dots joined in their order; a board not found
// leaves the image as it is.
QImage boardPreview(const cv::Mat& grey, const calib::BoardDetection& detection);

}  // namespace vgr::ui
