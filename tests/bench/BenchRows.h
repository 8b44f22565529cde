#pragma once
// One row of the benchmark: a method replayed over the bench frames, its timing split into
// steps that did the full job and steps that did not (an occluded or lost target does less
// work), and which object it followed in each step, by the simulator's ground truth.

#include "tests/bench/BenchFrames.h"
#include "tests/bench/BenchStats.h"
#include <Eigen/Core>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vgr::bench {

struct StepOutcome {
    bool fullJob = true;                        // did the whole step (a measured target)
    std::optional<Eigen::Vector3d> positionMm;  // of its target, camera frame
};

struct MethodRow {
    std::string name;
    std::string what;
    TimingSamples fullJob;
    TimingSamples otherSteps;
    int steps = 0;
    int onTarget = 0;   // steps whose position is on the clicked target
    int offTarget = 0;  // steps whose position is on another object, or on none
    int withoutPosition = 0;
    nlohmann::json toJson() const;
};

// A method under replay: its row and its two calls, and how many timed steps it gets.
struct ReplayedMethod {
    MethodRow row;
    std::function<bool()> select;                  // on frame 0
    std::function<StepOutcome(std::size_t)> step;  // on frame i
    int steps = 0;
    bool selectionFailed = false;
};

// How the benchmark replays: a method selects on frame 0 (not timed), then steps through frames
// 1..N-1 in order, each step timed; then it selects again and goes on. The restart keeps the
// replay's jump back from frame N-1 to 0 out of the timed steps. The methods take turns, one
// cycle of frames each, so that a change in the machine's load falls on every row alike.
void replayInTurn(const BenchFrames& frames, std::vector<ReplayedMethod>& methods,
                  const std::string& target);

}  // namespace vgr::bench
