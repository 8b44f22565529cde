#pragma once
// The six controlled axes, in the order used everywhere (arrays, tables, reports).

#include <array>
#include <optional>
#include <string_view>

namespace vgr {

enum class Axis { X = 0, Y, Z, Roll, Pitch, Yaw };
inline constexpr int kAxisCount = 6;
inline constexpr std::array<Axis, kAxisCount> kAllAxes{Axis::X,    Axis::Y,     Axis::Z,
                                                       Axis::Roll, Axis::Pitch, Axis::Yaw};

constexpr std::string_view axisName(Axis a) {
    constexpr std::array<std::string_view, kAxisCount> names{"x", "y", "z", "roll", "pitch", "yaw"};
    return names[static_cast<int>(a)];
}
constexpr bool isLinear(Axis a) { return static_cast<int>(a) < 3; }
std::optional<Axis> axisFromName(std::string_view name);

}  // namespace vgr
