// libFuzzer entry point (fuzz preset): every input through both EGM decoders.
//   cmake --preset fuzz && cmake --build --preset fuzz
//   build/fuzz/bin/fuzz_egm_parser -runs=1000000 build/fuzz/corpus

#include "EgmFuzzTarget.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string problem = vgr::egm::fuzz::checkOneInput(data, size);
    if (!problem.empty()) {
        std::fprintf(stderr, "EGM fuzz: %s\n", problem.c_str());
        std::abort();
    }
    return 0;
}
