#pragma once
// Writes a cell file atomically (core/common/AtomicFile.h: a temporary file in the same folder,
// synced, renamed over the target only once complete), so that a failed save leaves the old
// file as it was and says why.

#include "app/CellFile.h"
#include "core/common/Status.h"

#include <string>

namespace vgr::app {

Status saveCellFile(const CellFile& cell, const std::string& path);

}  // namespace vgr::app
