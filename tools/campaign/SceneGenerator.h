#pragma once
// The randomized scene campaign's scenes: each drawn from a seed and an index alone, so a scene
// is found again by its id. A tracking scene puts one printed target (rectangle, square or disc,
// 60-200 mm, tilted up to 30 degrees) on a plain or printed table, moving (a loop, a turn on a
// path, a turntable, a spin in place, an inclined actuator; up to 300 mm/s and 60 deg/s) among
// identical twins and under occluders, seen by a camera of drawn resolution, focal length, frame
// rate, latency and noise. A contour scene puts two points on a surface (a model car, a tilted
// plate) in any direction. Every scene is written as the JSON the scene parser reads, with the
// robot's start looking down at the target from the chosen standoff.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace vgr::campaign {

// One key figure of a scene, for the campaign's table and report.
struct SceneParameter {
    std::string key;
    double value = 0.0;
};

struct CampaignScene {
    std::string id;          // "s<seed>-<index>": the seed and the index redraw it
    std::string sceneClass;  // motion, shape and what makes it hard, e.g. "loop/rect/twins"
    bool contour = false;    // contour following (else tracking)
    nlohmann::json scene;    // what SceneParser reads
    double standoffMm = 600.0;
    double durationS = 8.0;
    std::uint64_t runSeed = 0;  // the headless run's --seed
    // The target's fastest speed over its motion (the lateral error's bound depends on it).
    double peakSpeedMmS = 0.0;
    std::vector<SceneParameter> parameters;
};

struct GeneratorSettings {
    double trackDurationS = 8.0;  // simulated seconds of a tracking scene
    // A contour scene runs long enough to travel its path at the contour speed and settle.
    double contourSpeedMmS = 50.0;  // the control stage's default
    double contourExtraS = 10.0;    // the run ends when the contour does
};

CampaignScene generateScene(std::uint64_t campaignSeed, int index,
                            const GeneratorSettings& settings = {});

}  // namespace vgr::campaign
