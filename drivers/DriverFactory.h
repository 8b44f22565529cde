#pragma once
// Builds camera and robot drivers from a URI-like string:
//   sim                   the simulated cell with the default scene (paper-tracking)
//   sim:NAME_OR_FILE      the simulated cell with a built-in scene name or a scene JSON file
//   playback:DIR          replays a recording made with --record (camera only)
//   egm:HOST:PORT         ABB Externally Guided Motion (robot)      -- not in this version
//   stereo:DEVICE         a stereo camera                            -- not in this version

#include "core/common/Status.h"
#include "drivers/Camera.h"
#include "drivers/Robot.h"

#include <cstdint>
#include <memory>
#include <string>

namespace vgr {
namespace sim {
class SimCell;
}

struct DriverSet {
    std::shared_ptr<Camera> camera;
    std::shared_ptr<Robot> robot;
    std::shared_ptr<sim::SimCell> cell;  // set for the simulated cell only
};

struct DriverOptions {
    std::uint64_t seed = 1;
};

Result<DriverSet> makeDrivers(const std::string& uri, const DriverOptions& options = {});

}  // namespace vgr
