#include "app/GuiMain.h"

#include <cstdio>

namespace vgr::app {

int runGui(const AppOptions&) {
    std::fprintf(stderr, "vgr-operator: the operator window is not built yet; use --headless\n");
    return 1;
}

}  // namespace vgr::app
