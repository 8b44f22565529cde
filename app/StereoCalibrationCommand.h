#pragma once
// `vgr-operator --calibrate-stereo DIR ...`: calibrates a stereo pair from a folder of board
// images, prints a table per view and every rejected pair with its reason, writes the YAML.

#include "app/CommandLine.h"
#include "core/calibration/CalibrationBoard.h"

namespace vgr::app {

// The board the command line describes (--board, --square, --charuco-marker).
calib::CalibrationBoard calibrationBoard(const BoardOptions& options);

// Exit code: 0 written, 1 the calibration could not be made or written.
int runStereoCalibration(const StereoCalibrationOptions& options);

}  // namespace vgr::app
