#pragma once
// A seeded random operator on the real operator session (CellLoop, which RealtimeRuntime runs
// on its threads for the GUI) in lockstep on the simulated cell: it clicks anywhere (on the target,
// off the image), re-picks, starts and stops, picks contours, runs step tests and auto-tune, loads
// bad and extreme gain profiles, disconnects and reconnects the robot and the camera, and feeds
// stale frames. SessionInvariants checks every command and snapshot after each action.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vgr::test {

struct MonkeyRun {
    std::string scene;
    std::uint64_t seed = 0;
    int actions = 0;
    double simulatedS = 0.0;
    std::size_t commands = 0;  // commands checked
    std::size_t frames = 0;    // frames the cell delivered
    std::map<std::string, int> actionCounts;
    std::map<std::string, int> modesSeen;
    std::vector<std::string> violations;  // empty: every invariant held
    std::string setupError;               // the cell could not be built
};

MonkeyRun runOperatorMonkey(const std::string& scene, std::uint64_t seed, int actions);

}  // namespace vgr::test
