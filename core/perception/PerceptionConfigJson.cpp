#include "core/perception/PerceptionConfigJson.h"

#include <functional>
#include <variant>
#include <vector>

namespace vgr {

namespace {

using nlohmann::json;

// One setting: where it lives in the config and what values it may take. Reading and writing
// share this list, so the two never disagree about a key.
struct Field {
    const char* key;
    std::variant<double*, int*, bool*> value;
    NumberRange range = NumberRange::any();
};

struct Group {
    const char* key;  // nullptr: the top level
    std::vector<Field> fields;
};

std::vector<Group> groupsOf(PerceptionConfig& c) {
    const NumberRange positive = NumberRange::positive();
    const NumberRange nonNegative = NumberRange::nonNegative();
    const auto unit = [](bool loOpen, bool hiOpen) {
        return NumberRange{0.0, 1.0, loOpen, hiOpen};
    };
    PlaneFitSettings& pf = c.planeFit;
    AssociationGates& g = c.gates;
    TrustThresholds& t = c.trust;
    PartialViewSettings& pv = c.partialView;
    ImageReacquireSettings& ir = c.imageReacquire;
    TargetMotionFilter::Settings& f = c.filter;
    return {
        {nullptr,
         {{"zMaxMm", &c.zMaxMm, positive},
          {"bandHalfWidthMm", &c.bandHalfWidthMm, positive},
          {"minBlobAreaPx", &c.minBlobAreaPx, NumberRange::closed(1, 1e9)},
          {"holeFillPx", &c.holeFillPx, NumberRange::closed(0, 1e9)},
          {"windowSizePx", &c.windowSizePx, NumberRange::closed(1, 51)},
          {"maxWindowGrowthPx", &c.maxWindowGrowthPx, NumberRange::closed(0, 200)},
          {"sizeGateRatio", &c.sizeGateRatio, {0.05, 1.0, true, false}},
          {"keepMaskInExplanation", &c.keepMaskInExplanation}}},
        {"planeFit",
         {{"maxPoints", &pf.maxPoints, NumberRange::closed(3, 1e9)},
          {"minPoints", &pf.minPoints, NumberRange::closed(3, 1e9)},
          {"iterations", &pf.iterations, NumberRange::closed(0, 20)},
          {"minOutlierThresholdMm", &pf.minOutlierThresholdMm, positive},
          {"maxTrustedResidualMm", &pf.maxTrustedResidualMm, positive}}},
        {"gates",
         {{"positionMm", &g.positionMm, positive},
          {"heightMm", &g.heightMm, positive},
          {"minVisibleAreaRatio", &g.minVisibleAreaRatio, unit(false, true)},
          {"minIdentityShare", &g.minIdentityShare, unit(true, false)},
          {"maxCoastS", &g.maxCoastS, NumberRange::closed(0.0, 60.0)},
          {"confidentSigmaRatio", &g.confidentSigmaRatio, unit(false, false)},
          {"cleanViewMaxAgeS", &g.cleanViewMaxAgeS, NumberRange::closed(0.0, 60.0)}}},
        {"trust",
         {{"minVisibleForPosition", &t.minVisibleForPosition, unit(false, false)},
          {"minVisibleForYaw", &t.minVisibleForYaw, unit(false, false)},
          {"minElongationForYaw", &t.minElongationForYaw, NumberRange::closed(1.0, 100.0)},
          {"minRectangleFillForYaw", &t.minRectangleFillForYaw, unit(false, false)},
          {"minVisibleForOrientation", &t.minVisibleForOrientation, unit(false, false)},
          {"minSpanMm", &t.minSpanMm, nonNegative}}},
        {"partialView",
         {{"enabled", &pv.enabled},
          {"occluderSearchPx", &pv.occluderSearchPx, NumberRange::closed(1, 400)},
          {"edgeBandMm", &pv.edgeBandMm, positive},
          {"maxOccludedEdgeShare", &pv.maxOccludedEdgeShare, unit(false, true)},
          {"edgeSigmaMm", &pv.edgeSigmaMm, positive},
          {"sizeSigmaMm", &pv.sizeSigmaMm, positive},
          {"maxSpanRatio", &pv.maxSpanRatio, {1.0, 2.0, true, true}},
          {"minTextureStdGrey", &pv.minTextureStdGrey, positive},
          {"textureMarginPx", &pv.textureMarginPx, NumberRange::closed(0, 20)},
          {"plainRunPx", &pv.plainRunPx, NumberRange::closed(1, 50)}}},
        {"imageReacquire",
         {{"enabled", &ir.enabled},
          {"minScore", &ir.minScore, unit(true, false)},
          {"maxDepthShare", &ir.maxDepthShare, unit(false, false)}}},
        {"filter",
         {{"accelerationSigmaMmS2", &f.accelerationSigmaMmS2, positive},
          {"curvatureSigmaPerMm", &f.curvatureSigmaPerMm, NumberRange::closed(0.0, 10.0)},
          {"accelerationTimeS", &f.accelerationTimeS, positive},
          {"measurementNoiseMm", &f.measurementNoiseMm, positive},
          {"initialVelocitySigmaMmS", &f.initialVelocitySigmaMmS, positive},
          {"steadyTurnTolerance", &f.steadyTurnTolerance, nonNegative},
          {"maxArcGapS", &f.maxArcGapS, nonNegative}}},
    };
}

void readFields(JsonReader& r, const std::vector<Field>& fields) {
    for (const Field& f : fields) {
        if (auto* d = std::get_if<double*>(&f.value)) **d = r.number(f.key, **d, f.range);
        if (auto* i = std::get_if<int*>(&f.value)) **i = r.integer(f.key, **i, f.range);
        if (auto* b = std::get_if<bool*>(&f.value)) **b = r.boolean(f.key, **b);
    }
}

json fieldsJson(const std::vector<Field>& fields) {
    json out = json::object();
    for (const Field& f : fields) std::visit([&](auto* v) { out[f.key] = *v; }, f.value);
    return out;
}

}  // namespace

void readPerceptionConfig(JsonReader& r, PerceptionConfig& config) {
    for (const Group& g : groupsOf(config)) {
        if (g.key == nullptr) {
            readFields(r, g.fields);
            continue;
        }
        const json* node = r.child(g.key);
        if (!node || !JsonReader::expectObject(*node, r.childPath(g.key), r.errors())) continue;
        JsonReader sub(*node, r.childPath(g.key), r.errors());
        readFields(sub, g.fields);
        sub.rejectUnknownKeys();
    }
    const int orientation = r.choice("orientation", {"plane-fit", "paper-windows"},
                                     config.orientation == OrientationMethod::PaperWindows);
    config.orientation =
        orientation == 1 ? OrientationMethod::PaperWindows : OrientationMethod::PlaneFit;
    if (config.windowSizePx % 2 == 0)
        r.errors().add(r.childPath("windowSizePx"), "out of range: must be odd");
}

json perceptionConfigJson(const PerceptionConfig& config) {
    PerceptionConfig c = config;
    json out = json::object();
    for (const Group& g : groupsOf(c)) {
        if (g.key == nullptr)
            out.update(fieldsJson(g.fields));
        else
            out[g.key] = fieldsJson(g.fields);
    }
    out["orientation"] = toString(c.orientation);
    return out;
}

}  // namespace vgr
