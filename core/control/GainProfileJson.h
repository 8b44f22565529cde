#pragma once
// Gain profiles as JSON, read with the one configuration reader (core/common/JsonReader.h): a
// profile file is one such object, and a cell file may hold one inline (its "gains" block).

#include "core/common/JsonReader.h"
#include "core/control/PidGains.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace vgr {

// Reads the profile object `node` at `path` ("" for a whole file); every problem is recorded.
std::optional<GainProfile> readGainProfile(const nlohmann::json& node, const std::string& path,
                                           JsonProblems& problems);
nlohmann::json gainProfileJson(const GainProfile& profile);

}  // namespace vgr
