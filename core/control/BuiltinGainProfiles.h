#pragma once
// The gain profiles shipped in resources/gains/, compiled into the binary (see
// core/control/CMakeLists.txt), so that `--gains default` needs no data path.

#include <span>
#include <string_view>

namespace vgr {

struct BuiltinGainProfileText {
    std::string_view name;
    std::string_view json;
};

std::span<const BuiltinGainProfileText> builtinGainProfileTexts();

}  // namespace vgr
