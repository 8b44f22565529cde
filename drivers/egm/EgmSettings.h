#pragma once
// How the EGM driver is set up: a plain value, given to the driver when it is made.

#include "core/common/Status.h"

#include <cstdint>
#include <string>

namespace vgr::egm {

struct EgmSettings {
    // The controller: only datagrams from this address are read, and answers go back to the
    // port they came from (the controller is the client).
    std::string controllerHost = "127.0.0.1";
    // The local UDP port the driver binds (the controller's UCdevice points at it); 0 binds any
    // free port (EgmDriver::localPort() tells which).
    std::uint16_t port = 6510;
    std::string bindHost;  // local interface; empty = all
    // No valid controller message for this long is a lost link: the state says so, the loops
    // stop, and nothing moves until the operator starts again.
    double linkTimeoutS = 0.050;
    // A command older than this (from the control thread) is stale: the robot holds where it is.
    double commandTimeoutS = 0.100;
    // Every correction is clamped: at most this far from the feedback pose...
    double maxDeviationMm = 100.0;
    double maxDeviationRad = 0.5;
    // ...and it moves from one answer to the next no faster than these.
    double maxSpeedMmS = 1000.0;
    double maxAngularSpeedRadS = 3.0;
};

// "HOST:PORT" of an `egm:HOST:PORT` driver URI, with the defaults for everything else.
Result<EgmSettings> egmSettingsFromAddress(const std::string& hostPort);
// Checks every field; the message names the one that is wrong.
Status validate(const EgmSettings& settings);

}  // namespace vgr::egm
