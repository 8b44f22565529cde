#include "core/control/Axis.h"

#include <algorithm>
#include <cctype>

namespace vgr {

std::optional<Axis> axisFromName(std::string_view name) {
    for (Axis a : kAllAxes) {
        const std::string_view candidate = axisName(a);
        if (candidate.size() == name.size() &&
            std::equal(candidate.begin(), candidate.end(), name.begin(), [](char c, char n) {
                return c == static_cast<char>(std::tolower(static_cast<unsigned char>(n)));
            }))
            return a;
    }
    return std::nullopt;
}

}  // namespace vgr
