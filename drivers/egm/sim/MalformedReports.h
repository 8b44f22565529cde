#pragma once
// Valid protobuf that is a wrong EgmRobot: each variant of a good report misses a field a
// controller always sends, or carries a value no controller sends (NaN, infinity, a
// non-unit quaternion, a coordinate 1000 km away, a wrong message type, an unknown enum value).
// The fault-injecting path sends them; the driver must ignore every one.

#include "drivers/egm/EgmMessages.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vgr::egm {

struct MalformedReport {
    std::string what;
    std::vector<std::uint8_t> bytes;
};

std::vector<MalformedReport> malformedRobotReports(const RobotReport& good);

}  // namespace vgr::egm
