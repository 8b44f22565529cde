// libFuzzer entry point of one fuzz target (fuzz preset); VGR_FUZZ_CHECK names its check.
//   cmake --preset fuzz && nice cmake --build --preset fuzz -j2
//   build/fuzz/bin/fuzz_scene_json -runs=1000000 -jobs=1 CORPUS_COPY tests/fuzz/corpus/scene_json
// (tools/run-fuzzers.sh runs them all, one at a time.)

#include "FuzzTargets.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string problem = vgr::fuzz::VGR_FUZZ_CHECK(data, size);
    if (!problem.empty()) {
        std::fprintf(stderr, "fuzz finding: %s\n", problem.c_str());
        std::abort();
    }
    return 0;
}
