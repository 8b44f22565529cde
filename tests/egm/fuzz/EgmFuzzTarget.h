#pragma once
// One fuzz input through both EGM decoders, checking what must hold for any bytes: no crash,
// and whatever decodes is finite, a proper rotation, and survives an encode/decode round trip.
// Shared by the libFuzzer target (fuzz preset) and the seeded corpus replay in ctest.

#include <cstddef>
#include <cstdint>
#include <string>

namespace vgr::egm::fuzz {

// Returns an empty string, or what was violated.
std::string checkOneInput(const std::uint8_t* data, std::size_t size);

}  // namespace vgr::egm::fuzz
