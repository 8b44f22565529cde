// The EGM decoders against a seeded mutation corpus (the release build's stand-in for libFuzzer,
// label `fuzz`): seeds from SeedCorpus, mutated by bit flips, byte changes, inserts, deletes,
// truncation, splices and protobuf-aware edits (varint and length bytes), each input checked by
// EgmFuzzTarget. Reproducible from its seed.
//   test_egm_fuzz_corpus [INPUTS [SEED]]      (ctest runs 200000; the campaign 1000000 or more)

#include "drivers/egm/EgmMessages.h"

#include "EgmFuzzTarget.h"
#include "SeedCorpus.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <limits>
#include <random>
#include <string>

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes mutate(const Bytes& seed, const std::vector<Bytes>& corpus, std::mt19937_64& rng) {
    Bytes b = seed;
    auto pick = [&](std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n)(rng);
    };
    const int edits = 1 + static_cast<int>(pick(7));
    for (int e = 0; e < edits; ++e) {
        switch (pick(8)) {
            case 0:  // flip a bit
                if (!b.empty()) b[pick(b.size() - 1)] ^= static_cast<std::uint8_t>(1u << pick(7));
                break;
            case 1:  // set a byte to an interesting value
                if (!b.empty()) {
                    static const std::uint8_t kInteresting[] = {0x00, 0x01, 0x7f, 0x80, 0xff,
                                                                0x08, 0x0a, 0x12, 0x1a, 0x09};
                    b[pick(b.size() - 1)] = kInteresting[pick(std::size(kInteresting) - 1)];
                }
                break;
            case 2:  // insert random bytes
                b.insert(b.begin() + static_cast<std::ptrdiff_t>(pick(b.size())), pick(8) + 1,
                         static_cast<std::uint8_t>(rng()));
                break;
            case 3:  // delete a run
                if (!b.empty()) {
                    const std::size_t at = pick(b.size() - 1);
                    const std::size_t n = std::min(b.size() - at, pick(8) + 1);
                    b.erase(b.begin() + static_cast<std::ptrdiff_t>(at),
                            b.begin() + static_cast<std::ptrdiff_t>(at + n));
                }
                break;
            case 4:  // truncate
                b.resize(pick(b.size()));
                break;
            case 5: {  // splice with another corpus entry
                const Bytes& other = corpus[pick(corpus.size() - 1)];
                const std::size_t cut = pick(b.size()), from = pick(other.size());
                b.resize(cut);
                b.insert(b.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
                break;
            }
            case 6:  // a long varint or a huge length where a byte was
                if (!b.empty()) {
                    const std::size_t at = pick(b.size() - 1);
                    const std::uint8_t longVarint[] = {0xff, 0xff, 0xff, 0xff, 0x0f};
                    b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), std::begin(longVarint),
                             std::end(longVarint));
                }
                break;
            default:  // overwrite 8 bytes with a special double (NaN, inf, huge, denormal)
                if (b.size() >= 8) {
                    static const double kSpecial[] = {std::numeric_limits<double>::quiet_NaN(),
                                                      std::numeric_limits<double>::infinity(),
                                                      -1e300,
                                                      4.9e-324,
                                                      1e5,
                                                      -0.0};
                    const double d = kSpecial[pick(std::size(kSpecial) - 1)];
                    std::memcpy(b.data() + pick(b.size() - 8), &d, 8);
                }
        }
    }
    return b;
}

}  // namespace

int main(int argc, char** argv) {
    const long inputs = argc > 1 ? std::atol(argv[1]) : 200000;
    const unsigned long long seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
    if (inputs <= 0) {
        std::fprintf(stderr, "usage: test_egm_fuzz_corpus [INPUTS [SEED]]\n");
        return 2;
    }
    std::vector<Bytes> corpus = vgr::egm::fuzz::seedCorpus();
    const std::size_t seeds = corpus.size();
    std::mt19937_64 rng(seed);
    long decodedRobot = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < inputs; ++i) {
        const Bytes& base = i < static_cast<long>(seeds) ? corpus[static_cast<std::size_t>(i)]
                                                         : corpus[rng() % corpus.size()];
        const Bytes input = i < static_cast<long>(seeds) ? base : mutate(base, corpus, rng);
        const std::string problem = vgr::egm::fuzz::checkOneInput(input.data(), input.size());
        if (!problem.empty()) {
            std::fprintf(stderr, "input %ld (seed %llu, %zu bytes): %s\n", i, seed, input.size(),
                         problem.c_str());
            return 1;
        }
        // Inputs that still decode are worth mutating further (a poor man's coverage feedback).
        if (vgr::egm::decodeRobotReport(input).ok()) {
            ++decodedRobot;
            if (corpus.size() < 4096 && input != base) corpus.push_back(input);
        }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "EGM fuzz corpus: %ld inputs (seed %llu, %zu seeds, corpus grew to %zu) in %.1f s, "
        "%.0f inputs/s; %ld decoded as EgmRobot; no crash, no invariant broken\n",
        inputs, seed, seeds, corpus.size(), s, static_cast<double>(inputs) / s, decodedRobot);
    return 0;
}
