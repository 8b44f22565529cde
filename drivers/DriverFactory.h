#pragma once
// Builds camera and robot drivers from a URI-like string:
//   sim                   the simulated cell with the default scene (paper-tracking)
//   sim:NAME_OR_FILE      the simulated cell with a built-in scene name or a scene JSON file
//   playback:DIR          replays a recording made with --record (camera only)
//   egm:HOST:PORT         ABB Externally Guided Motion (robot only; HOST is the controller,
//                         PORT the local UDP port it sends to): see makeRobot
//   stereo:SOURCE         a stereo camera (camera only): stereo:v4l2:/dev/video0,/dev/video2,
//                         stereo:sbs:/dev/video0, stereo:files:LEFT_PATTERN,RIGHT_PATTERN[@FPS],
//                         each with ?OPTIONS (drivers/stereo/StereoCameraSettings.h)

#include "core/common/Status.h"
#include "drivers/Camera.h"
#include "drivers/Robot.h"
#include "drivers/egm/EgmSettings.h"
#include "drivers/stereo/StereoCameraSettings.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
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
    // The runtime's clock (seconds): a real camera stamps its frames with it. Empty: the steady
    // clock's seconds.
    std::function<double()> clock;
    // A stereo camera's: its settings from a cell file (they override the URI's options), the
    // cell's calibration file (when the URI names none) and matcher.
    std::optional<stereo::StereoCameraSettings> stereoCamera;
    std::string calibrationFile;
    std::optional<stereo::StereoMatcherSettings> matcher;
};

Result<DriverSet> makeDrivers(const std::string& uri, const DriverOptions& options = {});

// A robot driver alone, for a robot URI (egm:HOST:PORT). `clock` is the runtime's clock: the
// driver stamps its states and judges the age of commands with it. `egmSettings`, when given,
// are the driver's settings (a cell file's), else the defaults for the URI's address.
Result<std::shared_ptr<Robot>> makeRobot(const std::string& uri, std::function<double()> clock,
                                         const egm::EgmSettings* egmSettings = nullptr);

}  // namespace vgr
