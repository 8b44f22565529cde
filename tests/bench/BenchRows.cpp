#include "tests/bench/BenchRows.h"

namespace vgr::bench {

namespace {
// Plates lie at least 100 mm apart, centre to centre: 40 mm tells them apart.
constexpr double kIdentityRadiusMm = 40.0;
}  // namespace

nlohmann::json MethodRow::toJson() const {
    return {{"what", what},
            {"steps", steps},
            {"full_job", vgr::bench::toJson(fullJob.summary())},
            {"other_steps", vgr::bench::toJson(otherSteps.summary())},
            {"on_target", onTarget},
            {"off_target", offTarget},
            {"without_position", withoutPosition}};
}

void replayInTurn(const BenchFrames& frames, std::vector<ReplayedMethod>& methods,
                  const std::string& target) {
    const std::size_t n = frames.frames.size();
    for (bool more = true; more;) {
        more = false;
        for (ReplayedMethod& m : methods) {
            MethodRow& row = m.row;
            if (m.selectionFailed || row.steps >= m.steps) continue;
            if (!m.select()) {
                m.selectionFailed = true;
                continue;
            }
            for (std::size_t i = 1; i < n && row.steps < m.steps; ++i) {
                StepOutcome outcome;
                const double ms = timeMs([&] { outcome = m.step(i); });
                (outcome.fullJob ? row.fullJob : row.otherSteps).add(ms);
                ++row.steps;
                if (!outcome.positionMm) {
                    ++row.withoutPosition;
                } else {
                    const std::string who =
                        identify(frames.frames[i], *outcome.positionMm, kIdentityRadiusMm);
                    (who == target ? row.onTarget : row.offTarget) += 1;
                }
            }
            more = more || row.steps < m.steps;
        }
    }
}

}  // namespace vgr::bench
