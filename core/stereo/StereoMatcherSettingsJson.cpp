#include "core/stereo/StereoMatcherSettingsJson.h"

#include <utility>
#include <vector>

namespace vgr::stereo {

namespace {

using nlohmann::json;

// One integer knob: its JSON key and where it lives. Reading and writing share the list, so the
// two never disagree about a key. Ranges beyond the type's are checked by problemsOf().
std::vector<std::pair<const char*, int*>> knobsOf(StereoMatcherSettings& s) {
    return {{"numDisparities", &s.numDisparities},
            {"minDisparity", &s.minDisparity},
            {"blockSize", &s.blockSize},
            {"P1", &s.p1},
            {"P2", &s.p2},
            {"uniquenessRatio", &s.uniquenessRatio},
            {"textureThreshold", &s.textureThreshold},
            {"speckleWindowSize", &s.speckleWindowSize},
            {"speckleRange", &s.speckleRange},
            {"disp12MaxDiff", &s.disp12MaxDiff},
            {"preFilterCap", &s.preFilterCap}};
}

}  // namespace

void readMatcherSettings(JsonReader& r, StereoMatcherSettings& settings) {
    const int algorithm =
        r.choice("algorithm", matcherAlgorithmNames(), static_cast<int>(settings.algorithm));
    settings.algorithm = static_cast<MatcherAlgorithm>(algorithm);
    for (auto& [key, value] : knobsOf(settings))
        *value = r.integer(key, *value, NumberRange::closed(-100000, 100000));
    for (const SettingsProblem& p : problemsOf(settings))
        r.errors().add(r.childPath(p.field.c_str()), "out of range: " + p.problem);
}

json matcherSettingsJson(const StereoMatcherSettings& settings) {
    StereoMatcherSettings s = settings;
    json out{{"algorithm", toString(s.algorithm)}};
    for (auto& [key, value] : knobsOf(s)) out[key] = *value;
    return out;
}

}  // namespace vgr::stereo
