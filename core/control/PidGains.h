#pragma once
// Gains of the six loops, as data. A profile is loaded from and saved to JSON (atomically).
//
// Units: each loop's output is a velocity command for its axis (mm/s or rad/s), so kp is in 1/s,
// ki in 1/s^2 and kd is dimensionless. The gains therefore do not depend on the control rate.
// A profile file may instead give "perSample" gains (a position correction per loop sample, as
// the paper's 0.2 / 0.001 / 0.11 are); the parser converts them at the profile's rateHz
// (kp = kp' f, ki = ki' f^2, kd = kd') and the loops then compute only at that rate.

#include "core/common/Status.h"
#include "core/control/Axis.h"

#include <array>
#include <string>
#include <vector>

namespace vgr {

struct PidGains {
    double kp = 0.0;
    double ki = 0.0;
    double kd = 0.0;
    double derivativeFilterS = 0.02;  // time constant of the low-pass on the measured derivative
    double outputLimit = 0.0;         // |u| limit in the axis' output unit; 0 = none
    double rateLimit = 0.0;           // |du/dt| limit; 0 = none
    double setpointWeight =
        1.0;  // b: share of a set-point change the loop acts on at once (see AxisController)
};

struct GainProfile {
    std::string name;
    std::string description;
    double rateHz =
        100.0;  // control rate the gains were tuned at; the loops compute at most this often
    // True for per-sample profiles: the loops compute only at rateHz and hold their output in
    // between, as the sampled loop the gains were found on. False: every control tick.
    bool sampledAtRate = false;
    std::array<PidGains, kAxisCount> axes{};
    PidGains& operator[](Axis a) { return axes[static_cast<int>(a)]; }
    const PidGains& operator[](Axis a) const { return axes[static_cast<int>(a)]; }
};

Result<GainProfile> parseGainProfile(const std::string& jsonText, const std::string& sourceName);
Result<GainProfile> loadGainProfileFile(const std::string& path);
// Built-in profiles ("default", "paper"), embedded in the binary.
Result<GainProfile> loadBuiltinGainProfile(const std::string& name);
std::vector<std::string> builtinGainProfileNames();
// A built-in name, or else a file path.
Result<GainProfile> loadGainProfile(const std::string& nameOrFile);
std::string gainProfileToJson(const GainProfile& profile);
// Writes to a temporary file in the same folder, then renames it over the target.
Status saveGainProfileFile(const GainProfile& profile, const std::string& path);

}  // namespace vgr
