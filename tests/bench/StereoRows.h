#pragma once
// vgr-bench --stereo: each OpenCV matcher on the simulator's images, judged against its
// ground truth (bad pixels > 1 and > 2 px, unmatched counted as bad; mean error on the matched
// pixels) and timed (the whole stereo step: remap, match, reproject), at 640x480 with 128
// disparities, beside the focused match (the target's region and disparity band at full
// quality, the full frame at half resolution), given as ratios to full-frame SGBM; and beside
// them the opencv_contrib steps judged for issue 15 (SGBM + the WLS filter, the census
// matchers; ContribStereoSteps.h).

#include <nlohmann/json.hpp>

namespace vgr::bench {

struct StereoBenchOptions {
    int frames = 12;
    int threads = 2;  // the machine's two cores
};

// Prints the table; returns it as JSON. `ok` is false when a row could not be run.
nlohmann::json runStereoRows(const StereoBenchOptions& options, bool& ok);

}  // namespace vgr::bench
