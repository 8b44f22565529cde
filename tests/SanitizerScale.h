#pragma once
// How many times slower a sanitized build runs, from the environment the sanitizer presets set
// (VGR_REAL_TIME_WAIT_SCALE, VGR_SIMULATED_CLOCK_SLOWDOWN; CMakePresets.json). A test multiplies
// its waits on the real-time clock by it, and divides a wall-clock speed it judges by it; never a
// figure that is a correctness property. Unset (the release build): 1, so release figures stay.

#include <QtGlobal>

namespace vgr::test {

// A factor of at least 1 from the environment variable `name`, else 1.
inline double scaleFromEnvironment(const char* name) {
    bool ok = false;
    const double s = qEnvironmentVariable(name).toDouble(&ok);
    return ok && s >= 1.0 ? s : 1.0;
}

// The factor for the real-time clock: wall-clock waits and speeds.
inline double realTimeScale() { return scaleFromEnvironment("VGR_REAL_TIME_WAIT_SCALE"); }

}  // namespace vgr::test
