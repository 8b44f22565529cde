#include "core/control/GainProfileJson.h"

#include <utility>

namespace vgr {

namespace {

using nlohmann::json;

void readAxis(JsonReader& axes, Axis axis, bool perSample, double rateHz, GainProfile& profile) {
    const std::string name(axisName(axis));
    const json* node = axes.child(name.c_str());
    const std::string path = axes.childPath(name.c_str());
    if (!node) {
        axes.errors().add(path, "missing required field");
        return;
    }
    if (!JsonReader::expectObject(*node, path, axes.errors())) return;
    JsonReader r(*node, path, axes.errors());
    PidGains g;
    const NumberRange nonNegative = NumberRange::nonNegative();
    g.kp = r.number("kp", g.kp, nonNegative);
    g.ki = r.number("ki", g.ki, nonNegative);
    g.kd = r.number("kd", g.kd, nonNegative);
    // A gain past a million is a typing error, and scaling it by the rate could overflow.
    constexpr double kMaxGain = 1e6;
    for (const auto& [key, value] : {std::pair{"kp", &g.kp}, {"ki", &g.ki}, {"kd", &g.kd}})
        if (*value > kMaxGain) {
            axes.errors().add(r.childPath(key), "out of range: must be <= 1e+06");
            *value = 0.0;
        }
    g.derivativeFilterS = r.number("derivativeFilterS", g.derivativeFilterS, nonNegative);
    g.outputLimit = r.number("outputLimit", g.outputLimit, nonNegative);
    g.rateLimit = r.number("rateLimit", g.rateLimit, nonNegative);
    g.setpointWeight = r.number("setpointWeight", g.setpointWeight, NumberRange::closed(0.0, 1.0));
    r.rejectUnknownKeys();
    if (perSample) {
        g.kp *= rateHz;
        g.ki *= rateHz * rateHz;
        // A per-sample difference times the rate is a derivative: kd keeps its value.
    }
    profile[axis] = g;
}

}  // namespace

std::optional<GainProfile> readGainProfile(const json& node, const std::string& path,
                                           JsonProblems& problems) {
    if (!JsonReader::expectObject(node, path, problems)) return std::nullopt;
    JsonReader r(node, path, problems);
    const std::size_t before = problems.count();
    GainProfile p;
    p.name = r.string("name", "");
    p.description = r.string("description", "");
    r.string("units", "");  // a note for people: the unit of each gain
    p.rateHz = r.number("rateHz", p.rateHz, {0.0, 10000.0, true, false});
    const bool perSample = r.choice("gainUnit", {"continuous", "perSample"}, 0) == 1;
    p.sampledAtRate = r.boolean("sampledAtRate", perSample);
    if (const json* axes = r.child("axes"); !axes) {
        problems.add(r.childPath("axes"), "missing required field");
    } else if (JsonReader::expectObject(*axes, r.childPath("axes"), problems)) {
        JsonReader a(*axes, r.childPath("axes"), problems);
        for (Axis axis : kAllAxes) readAxis(a, axis, perSample, p.rateHz, p);
        a.rejectUnknownKeys();
    }
    r.rejectUnknownKeys();
    if (problems.count() != before) return std::nullopt;
    return p;
}

json gainProfileJson(const GainProfile& profile) {
    json axes = json::object();
    for (Axis a : kAllAxes) {
        const PidGains& g = profile[a];
        axes[std::string(axisName(a))] = {{"kp", g.kp},
                                          {"ki", g.ki},
                                          {"kd", g.kd},
                                          {"derivativeFilterS", g.derivativeFilterS},
                                          {"outputLimit", g.outputLimit},
                                          {"rateLimit", g.rateLimit},
                                          {"setpointWeight", g.setpointWeight}};
    }
    return {{"name", profile.name},
            {"description", profile.description},
            {"units", "output = velocity (mm/s, rad/s) per unit error: kp 1/s, ki 1/s^2, kd 1"},
            {"gainUnit", "continuous"},
            {"rateHz", profile.rateHz},
            {"sampledAtRate", profile.sampledAtRate},
            {"axes", axes}};
}

}  // namespace vgr
