#pragma once
// The parsers of every file and argument the application reads, each as a fuzz target: a check
// that runs one input through the parser and judges the answer. A parser may refuse the input
// with a clear message (non-empty, naming the source) or accept it with a valid result (no NaN
// or infinity in what it returns); anything else is a finding. A crash, a hang or an escaped
// exception is caught by libFuzzer (the fuzz preset) or fails the corpus replay (ctest).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace vgr::fuzz {

// The name every input is given, so that a message can be checked for naming its source.
inline constexpr const char* kSourceName = "fuzz-input";

// Returns "" when the parser behaved, else what it did wrong.
using InputCheck = std::string (*)(const std::uint8_t* data, std::size_t size);

std::string checkSceneJson(const std::uint8_t* data, std::size_t size);
std::string checkGainProfileJson(const std::uint8_t* data, std::size_t size);
std::string checkLimitsJson(const std::uint8_t* data, std::size_t size);
std::string checkCellFile(const std::uint8_t* data, std::size_t size);
std::string checkRecordingSession(const std::uint8_t* data, std::size_t size);
std::string checkPcd(const std::uint8_t* data, std::size_t size);
std::string checkStereoCalibrationYaml(const std::uint8_t* data, std::size_t size);
std::string checkHandEyeCalibrationYaml(const std::uint8_t* data, std::size_t size);
// The input is the argument list, one argument per line.
std::string checkCommandLine(const std::uint8_t* data, std::size_t size);

struct FuzzTarget {
    std::string_view name;  // also the folder of its corpus under tests/fuzz/corpus
    InputCheck check;
};

std::span<const FuzzTarget> fuzzTargets();

}  // namespace vgr::fuzz
