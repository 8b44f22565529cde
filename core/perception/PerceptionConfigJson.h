#pragma once
// Perception settings as JSON (a cell file's "perception" block), read with the one
// configuration reader (core/common/JsonReader.h). Keys are the PerceptionConfig field names;
// nested settings are objects ("planeFit", "gates", "trust", "partialView", "imageReacquire",
// "filter"). Every key is optional and keeps the value the config already holds.

#include "core/common/JsonReader.h"
#include "core/perception/PerceptionConfig.h"

#include <nlohmann/json.hpp>

namespace vgr {

void readPerceptionConfig(JsonReader& reader, PerceptionConfig& config);
nlohmann::json perceptionConfigJson(const PerceptionConfig& config);

}  // namespace vgr
