#include "drivers/DriverFactory.h"

namespace vgr {

Result<DriverSet> makeDrivers(const std::string& uri, const DriverOptions&) {
    return Result<DriverSet>::failure("driver '" + uri + "': not available yet");
}

}  // namespace vgr
