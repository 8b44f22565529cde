#pragma once
// The campaign's pass criteria (issue 12), applied to a headless run's report, which is measured
// against the simulator's truth. A tracking scene whose target is never hidden in full (by the
// truth) must keep its identity (no switch), stay locked (>= 99 %), and hold lateral RMS <= 3 mm
// (target up to 100 mm/s; <= 10 mm up to 300 mm/s), standoff RMS <= 2 mm, tilt RMS <= 1.5 deg,
// yaw RMS <= 2 deg modulo the outline's symmetry (a disc has no yaw). A scene with full hides is
// judged on identity switches and re-acquisition only. A contour scene must reach its end (by
// the truth) with standoff and tilt RMS <= 3 mm and 3 deg.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace vgr::campaign {

struct Criterion {
    std::string name;  // e.g. "lateral_rms_mm"
    double measured = 0.0;
    double limit = 0.0;
    bool atMost = true;  // passes when measured <= limit (else >=)
    bool passed = true;
    bool present = true;  // false: the report lacks the figure, which fails the criterion
};

struct Verdict {
    bool passed = true;
    bool fullyHidden = false;  // judged on switches and re-acquisition only
    std::vector<Criterion> criteria;
    std::string failedSummary() const;  // "lateral_rms_mm 4.21 > 3" for each failed one
    std::vector<std::string> failedNames() const;
};

struct JudgeInput {
    const nlohmann::json* report = nullptr;  // null: no report was written
    int exitCode = -1;
    bool contour = false;
    double peakSpeedMmS = 0.0;  // the target's, by the scene's motion
};

Verdict judge(const JudgeInput& in);

}  // namespace vgr::campaign
