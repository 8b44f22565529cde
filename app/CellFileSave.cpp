#include "app/CellFileSave.h"

#include "core/common/AtomicFile.h"

namespace vgr::app {

// Through the core's syncing helper rather than QSaveFile: Qt 6.4's QSaveFile takes a short
// write (a full disk, a file-size limit) for a complete one and commits the truncated file
// (test_app_atomic_files).
Status saveCellFile(const CellFile& cell, const std::string& path) {
    const Status s = writeFileAtomically(path, cellFileToJson(cell));
    if (!s) return Status::failure("cannot save the cell file: " + s.message());
    return s;
}

}  // namespace vgr::app
