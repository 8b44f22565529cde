#pragma once
// Seeds for fuzzing the EGM decoders: good EgmRobot reports in many poses and states, every
// malformed variant, EgmSensor corrections including the 137-byte test vector.

#include <cstdint>
#include <vector>

namespace vgr::egm::fuzz {

std::vector<std::vector<std::uint8_t>> seedCorpus();

}  // namespace vgr::egm::fuzz
