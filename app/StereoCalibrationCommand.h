#pragma once
// `vgr-operator --calibrate-stereo DIR ...`: calibrates a stereo pair from a folder of board
// images, prints a table per view and every rejected pair with its reason, writes the YAML.

#include "app/CommandLine.h"

namespace vgr::app {

// Exit code: 0 written, 1 the calibration could not be made or written.
int runStereoCalibration(const StereoCalibrationOptions& options);

}  // namespace vgr::app
