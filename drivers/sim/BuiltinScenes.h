#pragma once
// The scene files of resources/scenes/, compiled into the binary so that the executable needs
// no data path. The table is generated at configure time (packaging/cmake/VgrEmbedJson.cmake).

#include <vector>

namespace vgr::sim {

struct BuiltinSceneText {
    const char* name;  // file name without .json
    const char* json;
};

const std::vector<BuiltinSceneText>& builtinSceneTexts();

}  // namespace vgr::sim
