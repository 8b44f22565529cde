#pragma once
// The pieces a campaign scene is drawn from: the camera, the tracking scene (target, motion,
// twins, occluders, table) and the contour scene (a surface and two points on it).

#include "tools/campaign/CampaignRandom.h"
#include "tools/campaign/SceneGenerator.h"
#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace vgr::campaign {

struct CameraDraw {
    int width = 640;
    int height = 480;
    double focalPx = 1000.0;
    double baselineMm = 90.0;
    double fps = 30.0;
    double latencyS = 0.010;
    double disparityNoisePx = 0.08;
    nlohmann::json toJson() const;
    // The camera's key figures for the campaign's table, after a scene's own.
    std::vector<SceneParameter> parameters() const;
    // Depth noise (1 sigma) at a distance: z^2 n / (f B).
    double depthNoiseMm(double distanceMm) const {
        return distanceMm * distanceMm * disparityNoisePx / (focalPx * baselineMm);
    }
    // The size of a printed block that spans `pixels` at a distance: a pattern the stereo
    // window (5 px) resolves.
    double blockForPixels(double pixels, double distanceMm) const {
        return pixels * distanceMm / focalPx;
    }
};

CameraDraw drawCamera(CampaignRandom& rng);
void buildTrackingScene(CampaignRandom& rng, const CameraDraw& camera,
                        const GeneratorSettings& settings, CampaignScene& out);
void buildContourScene(CampaignRandom& rng, const CameraDraw& camera,
                       const GeneratorSettings& settings, CampaignScene& out);

// The box the tool stays in: over the whole table (its centre at x = 600), as an arm of about
// 1.4 m reach mounted beside it would.
inline const Eigen::Vector3d kWorkspaceMinMm{-100.0, -800.0, 100.0};
inline const Eigen::Vector3d kWorkspaceMaxMm{1300.0, 800.0, 1400.0};

// The robot block: the tool at `toolMm` looking straight down (image up = base +x), the
// workspace above and the default limits.
nlohmann::json robotLookingDown(const Eigen::Vector3d& toolMm);

}  // namespace vgr::campaign
