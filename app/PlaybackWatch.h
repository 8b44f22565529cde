#pragma once
// `--headless --driver playback:DIR --mode watch`: perception over a recording, frame by frame
// as fast as the machine goes, with the cell's perception settings; the report gives each
// frame's status and timing. A damaged frame is reported with its file and what is wrong with
// it, and the run goes on with the next frame. No robot is moved: a recording has none.

#include "app/CellFile.h"
#include "app/CommandLine.h"

namespace vgr::app {

// `cell` has a playback camera (camera.uri playback:DIR). Returns the process exit code.
int runPlaybackWatch(const AppOptions& options, const CellFile& cell);

}  // namespace vgr::app
