#pragma once
// The operator window. Returns the process exit code.

#include "app/CommandLine.h"

namespace vgr::app {

int runGui(const AppOptions& options);

}  // namespace vgr::app
