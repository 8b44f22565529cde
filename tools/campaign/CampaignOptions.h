#pragma once
// vgr-campaign's command line.

#include "core/common/Status.h"

#include <cstdint>
#include <optional>
#include <string>

namespace vgr::campaign {

struct CampaignOptions {
    int scenes = 20;
    int first = 0;  // the index of the first scene: --first 17 --scenes 1 redraws scene 17 alone
    std::uint64_t seed = 1;
    int jobs = 2;
    double trackDurationS = 8.0;
    std::string reportPath;
    std::string outDir = "campaign-out";
    std::string operatorPath;  // empty: vgr-operator beside vgr-campaign
    std::string expectedFailuresPath;
    bool help = false;
};

// The options, or what is wrong with them (one message naming the option).
Result<CampaignOptions> parseCampaignOptions(int argc, char** argv);
const char* campaignUsage();

}  // namespace vgr::campaign
