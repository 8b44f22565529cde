// Writes the EGM seed corpus into a folder, one file per seed, for libFuzzer.
//   egm_fuzz_seeds DIR

#include "SeedCorpus.h"

#include <cstdio>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: egm_fuzz_seeds DIR\n");
        return 2;
    }
    const auto seeds = vgr::egm::fuzz::seedCorpus();
    for (std::size_t i = 0; i < seeds.size(); ++i) {
        std::ofstream f(std::string(argv[1]) + "/seed" + std::to_string(i), std::ios::binary);
        f.write(reinterpret_cast<const char*>(seeds[i].data()),
                static_cast<std::streamsize>(seeds[i].size()));
        if (!f) {
            std::fprintf(stderr, "egm_fuzz_seeds: cannot write into %s\n", argv[1]);
            return 1;
        }
    }
    std::printf("%zu seeds written to %s\n", seeds.size(), argv[1]);
    return 0;
}
