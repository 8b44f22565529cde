#pragma once
// Writes a cell file atomically (core/common/AtomicFile.h: a temporary file in the same folder,
// synced, renamed over the target only once complete), so that a failed save leaves the old
// file as it was and says why.

#include "app/CellFile.h"
#include "core/common/Status.h"
#include "core/stereo/StereoMatcherSettings.h"

#include <string>

namespace vgr::app {

Status saveCellFile(const CellFile& cell, const std::string& path);

// Replaces (or adds) the cell file's "stereo_matcher" block and leaves the rest of the file as
// it is, keys in their order (the Stereo tab's Save). The file must read as a cell file before
// and after; otherwise it is left alone and the message says why. Does file I/O: never on the
// GUI thread.
Status saveStereoMatcherIntoCellFile(const std::string& path,
                                     const stereo::StereoMatcherSettings& settings);

}  // namespace vgr::app
