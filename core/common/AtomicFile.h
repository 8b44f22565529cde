#pragma once
// Writing a file so that a crash, a full disk or a size limit never leaves half of it: the text
// goes to a temporary file beside the target (TARGET.XXXXXX), is flushed to the disk (fsync), and
// only then renamed over the target (and the folder synced, so the rename survives a power cut). On
// any failure the temporary file is removed, the old file stays as it was, and the message names
// the file and the reason (e.g. "No space left on device").

#include "core/common/Status.h"

#include <string>

namespace vgr {

Status writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace vgr
