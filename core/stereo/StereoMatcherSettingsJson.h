#pragma once
// The matcher settings as JSON (a cell file's "stereo_matcher" block, a scene camera's
// "matcher"), read with the one configuration reader (core/common/JsonReader.h). Keys are
// OpenCV's parameter names: "algorithm" ("sgbm", "hh", "3way", "bm"), "numDisparities",
// "minDisparity", "blockSize", "P1", "P2", "uniquenessRatio", "textureThreshold",
// "speckleWindowSize", "speckleRange", "disp12MaxDiff", "preFilterCap". Every key is optional
// and keeps the value the settings already hold; checks across fields (P2 > P1, a block size
// the chosen matcher takes) are reported under the key at fault.

#include "core/common/JsonReader.h"
#include "core/stereo/StereoMatcherSettings.h"

#include <nlohmann/json.hpp>

namespace vgr::stereo {

// Reads the keys of `reader`'s object into `settings` (the caller rejects unknown keys).
void readMatcherSettings(JsonReader& reader, StereoMatcherSettings& settings);
nlohmann::json matcherSettingsJson(const StereoMatcherSettings& settings);

}  // namespace vgr::stereo
