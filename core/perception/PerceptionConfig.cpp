#include "core/perception/PerceptionConfig.h"

#include <cmath>
#include <string>

namespace vgr {

const char* toString(OrientationMethod method) {
    switch (method) {
        case OrientationMethod::PlaneFit:
            return "plane-fit";
        case OrientationMethod::PaperWindows:
            return "paper-windows";
    }
    return "unknown";
}

namespace {

Status outOfRange(const char* field, double value, const char* allowed) {
    return Status::failure(std::string("perception config: ") + field + " = " +
                           std::to_string(value) + " is out of range (" + allowed + ")");
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

Status PerceptionConfig::validate() const {
    if (!positive(zMaxMm)) return outOfRange("zMaxMm", zMaxMm, "> 0");
    if (!positive(bandHalfWidthMm)) return outOfRange("bandHalfWidthMm", bandHalfWidthMm, "> 0");
    if (minBlobAreaPx < 1) return outOfRange("minBlobAreaPx", minBlobAreaPx, ">= 1");
    if (holeFillPx < 0) return outOfRange("holeFillPx", holeFillPx, ">= 0");
    if (windowSizePx < 1 || windowSizePx % 2 == 0 || windowSizePx > 51)
        return outOfRange("windowSizePx", windowSizePx, "odd, 1..51");
    if (maxWindowGrowthPx < 0 || maxWindowGrowthPx > 200)
        return outOfRange("maxWindowGrowthPx", maxWindowGrowthPx, "0..200");
    if (!(sizeGateRatio > 0.05 && sizeGateRatio <= 1.0))
        return outOfRange("sizeGateRatio", sizeGateRatio, "0.05 < r <= 1");
    if (planeFit.maxPoints < 3) return outOfRange("planeFit.maxPoints", planeFit.maxPoints, ">= 3");
    if (planeFit.minPoints < 3) return outOfRange("planeFit.minPoints", planeFit.minPoints, ">= 3");
    if (planeFit.iterations < 0 || planeFit.iterations > 20)
        return outOfRange("planeFit.iterations", planeFit.iterations, "0..20");
    if (!positive(planeFit.minOutlierThresholdMm))
        return outOfRange("planeFit.minOutlierThresholdMm", planeFit.minOutlierThresholdMm, "> 0");
    if (!positive(gates.positionMm)) return outOfRange("gates.positionMm", gates.positionMm, "> 0");
    if (!positive(gates.heightMm)) return outOfRange("gates.heightMm", gates.heightMm, "> 0");
    if (!(gates.minVisibleAreaRatio >= 0.0 && gates.minVisibleAreaRatio < 1.0))
        return outOfRange("gates.minVisibleAreaRatio", gates.minVisibleAreaRatio, "0..1");
    if (!(gates.minIdentityShare > 0.0 && gates.minIdentityShare <= 1.0))
        return outOfRange("gates.minIdentityShare", gates.minIdentityShare, "0 < s <= 1");
    if (!(gates.maxCoastS >= 0.0 && gates.maxCoastS <= 60.0))
        return outOfRange("gates.maxCoastS", gates.maxCoastS, "0..60");
    if (!(gates.confidentSigmaRatio >= 0.0 && gates.confidentSigmaRatio <= 1.0))
        return outOfRange("gates.confidentSigmaRatio", gates.confidentSigmaRatio, "0..1");
    if (!(gates.cleanViewMaxAgeS >= 0.0 && gates.cleanViewMaxAgeS <= 60.0))
        return outOfRange("gates.cleanViewMaxAgeS", gates.cleanViewMaxAgeS, "0..60");
    const PartialViewSettings& pv = partialView;
    if (pv.occluderSearchPx < 1 || pv.occluderSearchPx > 400)
        return outOfRange("partialView.occluderSearchPx", pv.occluderSearchPx, "1..400");
    const ImageReacquireSettings& ir = imageReacquire;
    if (!(ir.minScore > 0.0 && ir.minScore <= 1.0))
        return outOfRange("imageReacquire.minScore", ir.minScore, "(0, 1]");
    if (!(ir.maxDepthShare >= 0.0 && ir.maxDepthShare <= 1.0))
        return outOfRange("imageReacquire.maxDepthShare", ir.maxDepthShare, "0..1");
    if (!positive(pv.edgeBandMm)) return outOfRange("partialView.edgeBandMm", pv.edgeBandMm, "> 0");
    if (!(pv.maxOccludedEdgeShare >= 0.0 && pv.maxOccludedEdgeShare < 1.0))
        return outOfRange("partialView.maxOccludedEdgeShare", pv.maxOccludedEdgeShare, "0..1");
    if (!positive(pv.edgeSigmaMm))
        return outOfRange("partialView.edgeSigmaMm", pv.edgeSigmaMm, "> 0");
    if (!positive(pv.sizeSigmaMm))
        return outOfRange("partialView.sizeSigmaMm", pv.sizeSigmaMm, "> 0");
    if (!(pv.maxSpanRatio > 1.0 && pv.maxSpanRatio < 2.0))
        return outOfRange("partialView.maxSpanRatio", pv.maxSpanRatio, "1 < r < 2");
    if (!positive(pv.minTextureStdGrey))
        return outOfRange("partialView.minTextureStdGrey", pv.minTextureStdGrey, "> 0");
    if (pv.textureMarginPx < 0 || pv.textureMarginPx > 20)
        return outOfRange("partialView.textureMarginPx", pv.textureMarginPx, "0..20");
    if (pv.plainRunPx < 1 || pv.plainRunPx > 50)
        return outOfRange("partialView.plainRunPx", pv.plainRunPx, "1..50");
    if (!positive(filter.accelerationSigmaMmS2))
        return outOfRange("filter.accelerationSigmaMmS2", filter.accelerationSigmaMmS2, "> 0");
    if (!(filter.curvatureSigmaPerMm >= 0.0 && filter.curvatureSigmaPerMm <= 10.0))
        return outOfRange("filter.curvatureSigmaPerMm", filter.curvatureSigmaPerMm, "0..10");
    if (!positive(filter.accelerationTimeS))
        return outOfRange("filter.accelerationTimeS", filter.accelerationTimeS, "> 0");
    if (!positive(filter.measurementNoiseMm))
        return outOfRange("filter.measurementNoiseMm", filter.measurementNoiseMm, "> 0");
    if (!positive(filter.initialVelocitySigmaMmS))
        return outOfRange("filter.initialVelocitySigmaMmS", filter.initialVelocitySigmaMmS, "> 0");
    if (!positive(filter.steadyTurnTolerance))
        return outOfRange("filter.steadyTurnTolerance", filter.steadyTurnTolerance, "> 0");
    if (!positive(filter.maxArcGapS))
        return outOfRange("filter.maxArcGapS", filter.maxArcGapS, "> 0");
    return Status::success();
}

}  // namespace vgr
