#include "core/stereo/StereoMatcherSettings.h"

namespace vgr::stereo {

const std::vector<std::string>& matcherAlgorithmNames() {
    static const std::vector<std::string> names{"sgbm", "hh", "3way", "bm"};
    return names;
}

std::string toString(MatcherAlgorithm algorithm) {
    return matcherAlgorithmNames()[static_cast<std::size_t>(algorithm)];
}

int StereoMatcherSettings::effectiveP1() const { return p1 > 0 ? p1 : 8 * blockSize * blockSize; }

int StereoMatcherSettings::effectiveP2() const { return p2 > 0 ? p2 : 32 * blockSize * blockSize; }

std::vector<SettingsProblem> problemsOf(const StereoMatcherSettings& s) {
    std::vector<SettingsProblem> out;
    const auto check = [&](bool ok, const char* field, const std::string& what, int got) {
        if (!ok) out.push_back({field, what + " (got " + std::to_string(got) + ")"});
    };
    check(s.numDisparities > 0 && s.numDisparities % 16 == 0, "numDisparities",
          "must be a positive multiple of 16", s.numDisparities);
    check(s.blockSize % 2 == 1 && s.blockSize >= 1, "blockSize", "must be odd and positive",
          s.blockSize);
    if (s.algorithm == MatcherAlgorithm::Bm)
        check(s.blockSize >= 5 && s.blockSize <= 255, "blockSize",
              "StereoBM takes an odd block of 5 to 255", s.blockSize);
    else
        check(s.blockSize <= 31, "blockSize", "StereoSGBM takes an odd block of 1 to 31",
              s.blockSize);
    check(s.p1 >= 0, "P1", "must be >= 0 (0: 8*blockSize^2)", s.p1);
    check(s.p2 >= 0, "P2", "must be >= 0 (0: 32*blockSize^2)", s.p2);
    if (s.p1 >= 0 && s.p2 >= 0)
        check(s.effectiveP2() > s.effectiveP1(), "P2",
              "must be greater than P1 (" + std::to_string(s.effectiveP1()) + ")", s.effectiveP2());
    check(s.uniquenessRatio >= 0 && s.uniquenessRatio <= 100, "uniquenessRatio",
          "must be in [0, 100]", s.uniquenessRatio);
    check(s.textureThreshold >= 0, "textureThreshold", "must be >= 0", s.textureThreshold);
    check(s.speckleWindowSize >= 0, "speckleWindowSize", "must be >= 0 (0 disables)",
          s.speckleWindowSize);
    check(s.speckleRange >= 0, "speckleRange", "must be >= 0", s.speckleRange);
    check(s.disp12MaxDiff >= -1, "disp12MaxDiff", "must be >= -1 (-1 disables)", s.disp12MaxDiff);
    check(s.preFilterCap >= 1 && s.preFilterCap <= 63, "preFilterCap", "must be in [1, 63]",
          s.preFilterCap);
    return out;
}

Status validate(const StereoMatcherSettings& s) {
    const auto problems = problemsOf(s);
    if (problems.empty()) return Status::success();
    return Status::failure(problems.front().field + ": " + problems.front().problem);
}

}  // namespace vgr::stereo
