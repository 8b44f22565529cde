#pragma once
// The stereo matcher's settings: which OpenCV matcher (StereoSGBM in its SGBM, HH or 3WAY mode,
// or StereoBM) and the knobs it takes. Defaults follow OpenCV's documentation and its
// stereo_match sample; P1 and P2 left at 0 take the documented values 8·cn·bs² and 32·cn·bs².

#include "core/common/Status.h"

#include <string>
#include <vector>

namespace vgr::stereo {

enum class MatcherAlgorithm {
    Sgbm,      // StereoSGBM, MODE_SGBM: five directions, single pass
    SgbmHH,    // StereoSGBM, MODE_HH: eight directions, full two-pass (slow, most memory)
    Sgbm3Way,  // StereoSGBM, MODE_SGBM_3WAY: three directions, fastest SGBM
    Bm,        // StereoBM: local block matching, fastest, holes on weak texture
};

// "sgbm", "hh", "3way", "bm": the names the JSON form and the command line use.
const std::vector<std::string>& matcherAlgorithmNames();
std::string toString(MatcherAlgorithm algorithm);

struct StereoMatcherSettings {
    MatcherAlgorithm algorithm = MatcherAlgorithm::Sgbm;
    int numDisparities = 128;     // search range, a multiple of 16
    int minDisparity = 0;         // smallest disparity searched (px); the farthest depth
    int blockSize = 5;            // odd; SGBM 1..11 typical (3..7 best), BM 5..255
    int p1 = 0;                   // SGBM smoothness on ±1 px steps; 0: 8·cn·blockSize²
    int p2 = 0;                   // SGBM smoothness on larger steps (> p1); 0: 32·cn·blockSize²
    int uniquenessRatio = 10;     // % by which the best cost must beat the second best (5..15)
    int textureThreshold = 10;    // least texture sum in the block (SGBM: dropUntexturedMatches)
    int speckleWindowSize = 100;  // largest speckle region removed (px); 0 disables (50..200)
    int speckleRange = 2;         // disparity variation inside a speckle region (×16 inside)
    int disp12MaxDiff = 1;        // left-right check tolerance (px); -1 disables
    int preFilterCap = 31;        // clip of the prefiltered image (1..63)

    // The P1/P2 actually used (the defaults resolved), for a single-channel image.
    int effectiveP1() const;
    int effectiveP2() const;
    // The largest disparity searched, minDisparity + numDisparities - 1.
    int maxDisparity() const { return minDisparity + numDisparities - 1; }

    bool operator==(const StereoMatcherSettings&) const = default;
};

// What OpenCV would reject or misread, per field (the JSON key): {"numDisparities", "must be a
// positive multiple of 16 (got 100)"}. Empty when the settings are usable.
struct SettingsProblem {
    std::string field;
    std::string problem;
};
std::vector<SettingsProblem> problemsOf(const StereoMatcherSettings& settings);
// The first problem as "field: problem", or success.
Status validate(const StereoMatcherSettings& settings);

}  // namespace vgr::stereo
