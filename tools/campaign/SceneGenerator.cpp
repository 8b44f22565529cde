#include "tools/campaign/SceneGenerator.h"

#include "tools/campaign/CampaignRandom.h"
#include "tools/campaign/SceneParts.h"

#include <cstdio>

namespace vgr::campaign {

namespace {

std::string sceneId(std::uint64_t campaignSeed, int index) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "s%llu-%03d", static_cast<unsigned long long>(campaignSeed),
                  index);
    return buf;
}

}  // namespace

CampaignScene generateScene(std::uint64_t campaignSeed, int index,
                            const GeneratorSettings& settings) {
    CampaignRandom rng(sceneStreamSeed(campaignSeed, index));
    CampaignScene out;
    out.id = sceneId(campaignSeed, index);
    out.runSeed = rng.next() % 1000000007ULL;
    const CameraDraw camera = drawCamera(rng);
    // One scene in five follows a contour: the two tasks, tracking first.
    if (rng.chance(0.2))
        buildContourScene(rng, camera, settings, out);
    else
        buildTrackingScene(rng, camera, settings, out);
    out.scene["name"] = "campaign-" + out.id;
    out.scene["description"] = "Randomized campaign scene " + out.id + " (" + out.sceneClass + ")";
    return out;
}

}  // namespace vgr::campaign
