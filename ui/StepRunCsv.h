#pragma once
// A step-test run as CSV: one row per sample, time since the step and the set point, measured
// value and error in display units (mm for x, y, z; degrees for roll, pitch, yaw).

#include "core/common/Status.h"
#include "core/runtime/OperatorSession.h"

#include <QString>

namespace vgr::ui {

// mm for linear axes, degrees for angular ones: the factor from the run's internal unit.
double displayScale(Axis axis);
QString displayUnit(Axis axis);

QString stepRunToCsv(const StepRun& run);
// Written to a temporary file and renamed over `path`, so a reader never sees half a file.
Status writeStepRunCsv(const StepRun& run, const QString& path);

}  // namespace vgr::ui
