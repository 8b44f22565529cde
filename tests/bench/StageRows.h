#pragma once
// Rows for single stages, each against its alternatives on the same input in the same run: the
// band-pass (the step's hand-written loop against one cv::inRange over x, y, z, and an inRange
// on z alone, which does less), and the
// plane fit's median (std::nth_element, as in the step, against the histogram selection it
// replaced). Each row also checks that both give the same result.

#include "tests/bench/BenchFrames.h"
#include "tests/bench/BenchStats.h"
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace vgr::bench {

struct StageRow {
    std::string name;
    std::string what;
    TimingSamples ms;
};

struct StageRows {
    std::vector<StageRow> rows;
    bool sameResults = true;  // every alternative gave the step's result
    std::vector<std::string> differences;
    nlohmann::json toJson() const;
};

// Band-pass rows over frames 1..N-1 in replay order, and over noisy copies of four of them
// (30 % of the points without depth, 1 % with NaN x, at random: what a real matcher delivers
// on poor texture), `repetitions` calls each.
void addBandPassRows(const BenchFrames& frames, double bandCentreMm, double halfWidthMm,
                     double zMaxMm, int repetitions, StageRows& out);

// Plane-fit median rows on the distances of the target's points from their mean height, at 500
// and 2,500 points (the plane fit's limit), `repetitions` calls each.
void addMedianRows(const BenchFrames& frames, double bandCentreMm, double halfWidthMm,
                   double zMaxMm, int repetitions, StageRows& out);

}  // namespace vgr::bench
