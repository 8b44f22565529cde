#include "drivers/egm/EgmSettings.h"

#include <cmath>
#include <string>

namespace vgr::egm {

Result<EgmSettings> egmSettingsFromAddress(const std::string& hostPort) {
    using R = Result<EgmSettings>;
    const auto colon = hostPort.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == hostPort.size())
        return R::failure(
            "expected HOST:PORT (the controller's address and the local UDP port, "
            "e.g. 192.168.125.1:6510), got '" +
            hostPort + "'");
    EgmSettings s;
    s.controllerHost = hostPort.substr(0, colon);
    const std::string port = hostPort.substr(colon + 1);
    std::size_t used = 0;
    long value = -1;
    try {
        value = std::stol(port, &used);
    } catch (...) {
        used = 0;
    }
    if (used != port.size() || value < 1 || value > 65535)
        return R::failure("port '" + port + "' is not a number from 1 to 65535");
    s.port = static_cast<std::uint16_t>(value);
    if (Status v = validate(s); !v) return R::failure(v.message());
    return s;
}

Status validate(const EgmSettings& s) {
    auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
    if (s.controllerHost.empty()) return Status::failure("EGM settings: controllerHost is empty");
    if (!positive(s.linkTimeoutS) || s.linkTimeoutS > 10.0)
        return Status::failure("EGM settings: linkTimeoutS must be in (0, 10] s");
    if (!positive(s.commandTimeoutS) || s.commandTimeoutS > 10.0)
        return Status::failure("EGM settings: commandTimeoutS must be in (0, 10] s");
    if (!positive(s.maxDeviationMm)) return Status::failure("EGM settings: maxDeviationMm <= 0");
    if (!positive(s.maxDeviationRad)) return Status::failure("EGM settings: maxDeviationRad <= 0");
    if (!positive(s.maxSpeedMmS)) return Status::failure("EGM settings: maxSpeedMmS <= 0");
    if (!positive(s.maxAngularSpeedRadS))
        return Status::failure("EGM settings: maxAngularSpeedRadS <= 0");
    return Status::success();
}

}  // namespace vgr::egm
