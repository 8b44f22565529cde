// The operator monkey (OperatorMonkey.h) over many seeds, alternating the two built-in scenes.
// Fails when any invariant breaks, with the seed, the time and what broke.
//   test_closedloop_operator_monkey [SEEDS [ACTIONS_PER_SEED [FIRST_SEED]]]
// ctest runs 3 seeds of 40 actions; tools/reliability/run-monkey.sh the long run (>= 10000).

#include "OperatorMonkey.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>

int main(int argc, char** argv) {
    const int seeds = argc > 1 ? std::atoi(argv[1]) : 3;
    const int actions = argc > 2 ? std::atoi(argv[2]) : 40;
    const int firstSeed = argc > 3 ? std::atoi(argv[3]) : 1;
    if (seeds <= 0 || actions <= 0) {
        std::fprintf(stderr, "usage: test_closedloop_operator_monkey [SEEDS [ACTIONS [FIRST]]]\n");
        return 2;
    }
    const char* scenes[] = {"paper-tracking", "contour-car"};
    int failed = 0, total = 0;
    std::size_t commands = 0;
    double simulated = 0.0;
    std::map<std::string, int> counts, modes;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < seeds; ++i) {
        const std::uint64_t seed = static_cast<std::uint64_t>(firstSeed + i);
        const auto run = vgr::test::runOperatorMonkey(scenes[seed % 2], seed, actions);
        if (!run.setupError.empty()) {
            std::fprintf(stderr, "seed %llu (%s): cannot build the cell: %s\n",
                         static_cast<unsigned long long>(seed), run.scene.c_str(),
                         run.setupError.c_str());
            return 1;
        }
        total += run.actions;
        commands += run.commands;
        simulated += run.simulatedS;
        for (const auto& [k, v] : run.actionCounts) counts[k] += v;
        for (const auto& [k, v] : run.modesSeen) modes[k] += v;
        std::printf(
            "seed %3llu %-15s %4d actions %7.1f s simulated %6zu commands %5zu frames: %s\n",
            static_cast<unsigned long long>(seed), run.scene.c_str(), run.actions, run.simulatedS,
            run.commands, run.frames, run.violations.empty() ? "every invariant held" : "VIOLATED");
        for (const auto& v : run.violations) std::printf("    %s\n", v.c_str());
        if (!run.violations.empty()) ++failed;
        std::fflush(stdout);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("\n%d actions over %d seeds, %.0f s simulated, %zu commands checked, in %.1f s\n",
                total, seeds, simulated, commands, s);
    std::printf("actions:");
    for (const auto& [k, v] : counts) std::printf(" %s %d,", k.c_str(), v);
    std::printf("\nticks by mode:");
    for (const auto& [k, v] : modes) std::printf(" %s %d,", k.c_str(), v);
    std::printf("\n%d of %d seeds broke an invariant\n", failed, seeds);
    return failed == 0 ? 0 : 1;
}
