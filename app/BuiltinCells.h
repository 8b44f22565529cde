#pragma once
// The cell files of resources/cells/, compiled into the binary so that the executable needs no
// data path. The table is generated at configure time (packaging/cmake/VgrEmbedJson.cmake).

#include <vector>

namespace vgr::app {

struct BuiltinCellText {
    const char* name;  // file name without .json
    const char* json;
};

const std::vector<BuiltinCellText>& builtinCellTexts();

}  // namespace vgr::app
