#pragma once
// `vgr-operator --calibrate-hand-eye --scenario SCENE --board ... --square ... --output FILE`:
// the whole camera-mount calibration on the simulated cell, in lockstep. The robot visits the
// generated poses through the control stage's safety limiter (the path every mode's commands
// take); at each pose both images are taken once the robot stands still. The stereo pair is
// calibrated from these views (or its calibration read from --stereo), the mount solved with
// all five methods, the table printed, and the chosen mount written as the YAML that
// --camera-mount reads.

#include "app/CommandLine.h"

namespace vgr::app {

// Exit code (app/ExitCode.h): 0 written; 1 the calibration could not be made (board not in
// view, poses refused, too few samples); 2 bad input (scene, board, --stereo file); 4 the file
// could not be written.
int runHandEyeCalibration(const HandEyeCalibrationOptions& options);

}  // namespace vgr::app
