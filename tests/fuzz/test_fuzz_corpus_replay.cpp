// Replays one fuzz target's corpus (tests/fuzz/corpus/TARGET: seeds made from the real files,
// and every finding once fixed) through its check, in the release build. A crash fails the run
// as a crash; a check's verdict fails it with the input's name.
//   test_fuzz_corpus_replay TARGET CORPUS_DIR

#include "FuzzTargets.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: test_fuzz_corpus_replay TARGET CORPUS_DIR\n");
        return 2;
    }
    const std::string name = argv[1];
    const auto targets = vgr::fuzz::fuzzTargets();
    const auto target =
        std::find_if(targets.begin(), targets.end(),
                     [&](const vgr::fuzz::FuzzTarget& t) { return t.name == name; });
    if (target == targets.end()) {
        std::fprintf(stderr, "test_fuzz_corpus_replay: no fuzz target named '%s'\n", name.c_str());
        return 2;
    }
    std::vector<std::filesystem::path> inputs;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(argv[2], error))
        if (entry.is_regular_file()) inputs.push_back(entry.path());
    if (error || inputs.empty()) {
        std::fprintf(stderr, "%s: no corpus to replay (%s)\n", argv[2], error.message().c_str());
        return 1;
    }
    std::sort(inputs.begin(), inputs.end());
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& path : inputs) {
        std::ifstream in(path, std::ios::binary);
        const std::vector<char> bytes{std::istreambuf_iterator<char>(in),
                                      std::istreambuf_iterator<char>()};
        const std::string problem =
            target->check(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        if (!problem.empty()) {
            std::fprintf(stderr, "%s: %s\n", path.string().c_str(), problem.c_str());
            return 1;
        }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %zu corpus inputs replayed in %.3f s, every one refused clearly or valid\n",
                name.c_str(), inputs.size(), s);
    return 0;
}
