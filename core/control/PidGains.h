#pragma once
// Gains of the six loops, as data. A profile is loaded from and saved to JSON (atomically).

#include "core/common/Status.h"
#include "core/control/Axis.h"

#include <array>
#include <string>

namespace vgr {

struct PidGains {
    double kp = 0.0;
    double ki = 0.0;
    double kd = 0.0;
    double derivativeFilterS = 0.02;  // time constant of the low-pass on the measured derivative
    double outputLimit = 0.0;         // |u| limit in the axis' output unit; 0 = none
    double rateLimit = 0.0;           // |du/dt| limit; 0 = none
};

struct GainProfile {
    std::string name;
    std::string description;
    double rateHz = 100.0;  // control rate the gains were tuned at
    std::array<PidGains, kAxisCount> axes{};
    PidGains& operator[](Axis a) { return axes[static_cast<int>(a)]; }
    const PidGains& operator[](Axis a) const { return axes[static_cast<int>(a)]; }
};

Result<GainProfile> parseGainProfile(const std::string& jsonText, const std::string& sourceName);
Result<GainProfile> loadGainProfileFile(const std::string& path);
// Built-in profiles ("default", "paper"), embedded in the binary.
Result<GainProfile> loadBuiltinGainProfile(const std::string& name);
// A built-in name, or else a file path.
Result<GainProfile> loadGainProfile(const std::string& nameOrFile);
std::string gainProfileToJson(const GainProfile& profile);
// Writes to a temporary file in the same folder, then renames it over the target.
Status saveGainProfileFile(const GainProfile& profile, const std::string& path);

}  // namespace vgr
