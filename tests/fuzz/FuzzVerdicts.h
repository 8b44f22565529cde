#pragma once
// Shared judgements of the fuzz checks: a refusal must say what is wrong and where; an accepted
// value must be finite.

#include "FuzzTargets.h"
#include <Eigen/Core>

#include <cmath>
#include <string>

namespace vgr::fuzz {

// "" when `message` is a clear refusal: not empty and naming the input.
inline std::string judgeRefusal(const std::string& message) {
    if (message.empty()) return "refused the input without a message";
    if (message.find(kSourceName) == std::string::npos)
        return "refused the input with a message that does not name it: " + message;
    return {};
}

inline std::string finite(double v, const char* what) {
    return std::isfinite(v) ? std::string() : std::string("accepted a non-finite ") + what;
}

template <typename Derived>
std::string finite(const Eigen::MatrixBase<Derived>& m, const char* what) {
    return m.allFinite() ? std::string() : std::string("accepted a non-finite ") + what;
}

inline std::string asText(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace vgr::fuzz
