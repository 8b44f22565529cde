#pragma once
// Builds camera and robot drivers from a URI-like string:
//   sim                   the simulated cell with the default scene (paper-tracking)
//   sim:NAME_OR_FILE      the simulated cell with a built-in scene name or a scene JSON file
//   playback:DIR          replays a recording made with --record (camera only)
//   egm:HOST:PORT         ABB Externally Guided Motion (robot only; HOST is the controller,
//                         PORT the local UDP port it sends to): see makeRobot
//   stereo:DEVICE         a stereo camera                            -- not in this version

#include "core/common/Status.h"
#include "drivers/Camera.h"
#include "drivers/Robot.h"
#include "drivers/egm/EgmSettings.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace vgr {

// The drivers of a cell, whatever they are. What only a simulated cell has (its truth, the
// hand-moved target) is asked for apart: sim::simulatedCellBehind(*camera).
struct DriverSet {
    std::shared_ptr<Camera> camera;
    std::shared_ptr<Robot> robot;
};

struct DriverOptions {
    std::uint64_t seed = 1;
};

Result<DriverSet> makeDrivers(const std::string& uri, const DriverOptions& options = {});

// A robot driver alone, for a robot URI (egm:HOST:PORT). `clock` is the runtime's clock: the
// driver stamps its states and judges the age of commands with it. `egmSettings`, when given,
// are the driver's settings (a cell file's), else the defaults for the URI's address.
Result<std::shared_ptr<Robot>> makeRobot(const std::string& uri, std::function<double()> clock,
                                         const egm::EgmSettings* egmSettings = nullptr);

}  // namespace vgr
