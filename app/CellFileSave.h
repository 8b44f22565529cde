#pragma once
// Writes a cell file atomically (QSaveFile: a temporary file in the same folder, renamed over
// the target only once complete), so that a failed save leaves the old file as it was.

#include "app/CellFile.h"
#include "core/common/Status.h"

#include <string>

namespace vgr::app {

Status saveCellFile(const CellFile& cell, const std::string& path);

}  // namespace vgr::app
