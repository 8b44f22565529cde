#include "core/control/PidGains.h"

#include "core/control/BuiltinGainProfiles.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace vgr {
namespace {

using nlohmann::json;

constexpr const char* kAxisKeys[] = {
    "kp", "ki", "kd", "derivativeFilterS", "outputLimit", "rateLimit", "setpointWeight"};

Status readNonNegative(const json& obj, const char* key, const std::string& where, double& out) {
    const auto it = obj.find(key);
    if (it == obj.end()) return Status::success();  // optional: keep the default
    if (!it->is_number())
        return Status::failure(where + "." + key + ": expected a number, got " + it->dump());
    const double v = it->get<double>();
    if (!std::isfinite(v) || v < 0.0)
        return Status::failure(where + "." + key + ": must be a finite number >= 0, got " +
                               it->dump());
    out = v;
    return Status::success();
}

Status parseAxis(const json& obj, const std::string& where, PidGains& g) {
    if (!obj.is_object()) return Status::failure(where + ": expected an object");
    for (const auto& [key, value] : obj.items()) {
        bool known = false;
        for (const char* k : kAxisKeys) known = known || key == k;
        if (!known)
            return Status::failure(where + ": unknown field \"" + key +
                                   "\" (expected kp, ki, kd, derivativeFilterS, outputLimit, "
                                   "rateLimit, setpointWeight)");
    }
    for (auto [key, field] : {std::pair{"kp", &g.kp},
                              {"ki", &g.ki},
                              {"kd", &g.kd},
                              {"derivativeFilterS", &g.derivativeFilterS},
                              {"outputLimit", &g.outputLimit},
                              {"rateLimit", &g.rateLimit},
                              {"setpointWeight", &g.setpointWeight}}) {
        if (Status s = readNonNegative(obj, key, where, *field); !s) return s;
    }
    if (g.setpointWeight > 1.0)
        return Status::failure(where + ".setpointWeight: must be within [0, 1]");
    return Status::success();
}

}  // namespace

Result<GainProfile> parseGainProfile(const std::string& jsonText, const std::string& sourceName) {
    json doc;
    try {
        doc = json::parse(jsonText);
    } catch (const json::parse_error& e) {
        return Result<GainProfile>::failure(sourceName + ": not valid JSON: " + e.what());
    }
    if (!doc.is_object())
        return Result<GainProfile>::failure(sourceName + ": expected a JSON object at the top");

    GainProfile p;
    p.name = doc.value("name", std::string{});
    p.description = doc.value("description", std::string{});
    if (const auto it = doc.find("rateHz"); it != doc.end()) {
        if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() <= 0.0 ||
            it->get<double>() > 10000.0)
            return Result<GainProfile>::failure(sourceName +
                                                ": rateHz: must be a number in (0, 10000]");
        p.rateHz = it->get<double>();
    }
    const std::string unit = doc.value("gainUnit", std::string{"continuous"});
    if (unit != "continuous" && unit != "perSample")
        return Result<GainProfile>::failure(sourceName + ": gainUnit: \"" + unit +
                                            "\" is not \"continuous\" or \"perSample\"");

    p.sampledAtRate = unit == "perSample";
    if (const auto it = doc.find("sampledAtRate"); it != doc.end()) {
        if (!it->is_boolean())
            return Result<GainProfile>::failure(sourceName +
                                                ": sampledAtRate: expected true or false");
        p.sampledAtRate = it->get<bool>();
    }
    const auto axes = doc.find("axes");
    if (axes == doc.end() || !axes->is_object())
        return Result<GainProfile>::failure(sourceName + ": axes: missing, or not an object");
    for (const auto& [key, value] : axes->items()) {
        if (!axisFromName(key))
            return Result<GainProfile>::failure(sourceName + ": axes: unknown axis \"" + key +
                                                "\" (expected x, y, z, roll, pitch, yaw)");
    }
    for (Axis a : kAllAxes) {
        const std::string where = sourceName + ": axes." + std::string(axisName(a));
        const auto it = axes->find(std::string(axisName(a)));
        if (it == axes->end()) return Result<GainProfile>::failure(where + ": missing");
        PidGains g;
        if (Status s = parseAxis(*it, where, g); !s)
            return Result<GainProfile>::failure(s.message());
        if (unit == "perSample") {
            g.kp *= p.rateHz;
            g.ki *= p.rateHz * p.rateHz;
            // A per-sample difference times the rate is a derivative: kd keeps its value.
        }
        p[a] = g;
    }
    return p;
}

Result<GainProfile> loadGainProfileFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Result<GainProfile>::failure(path + ": cannot open the gain profile for reading");
    std::ostringstream text;
    text << in.rdbuf();
    return parseGainProfile(text.str(), path);
}

Result<GainProfile> loadBuiltinGainProfile(const std::string& name) {
    for (const BuiltinGainProfileText& p : builtinGainProfileTexts())
        if (p.name == name)
            return parseGainProfile(std::string(p.json), "built-in gains '" + name + "'");
    std::string known;
    for (const BuiltinGainProfileText& p : builtinGainProfileTexts())
        known += (known.empty() ? "" : ", ") + std::string(p.name);
    return Result<GainProfile>::failure("no built-in gain profile named '" + name +
                                        "' (built-in: " + known + ")");
}

std::vector<std::string> builtinGainProfileNames() {
    std::vector<std::string> names;
    for (const BuiltinGainProfileText& p : builtinGainProfileTexts()) names.emplace_back(p.name);
    return names;
}

Result<GainProfile> loadGainProfile(const std::string& nameOrFile) {
    for (const BuiltinGainProfileText& p : builtinGainProfileTexts())
        if (p.name == nameOrFile) return loadBuiltinGainProfile(nameOrFile);
    return loadGainProfileFile(nameOrFile);
}

std::string gainProfileToJson(const GainProfile& profile) {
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
    const json doc = {
        {"name", profile.name},
        {"description", profile.description},
        {"units", "output = velocity (mm/s, rad/s) per unit error: kp 1/s, ki 1/s^2, kd 1"},
        {"gainUnit", "continuous"},
        {"rateHz", profile.rateHz},
        {"sampledAtRate", profile.sampledAtRate},
        {"axes", axes}};
    return doc.dump(2) + "\n";
}

Status saveGainProfileFile(const GainProfile& profile, const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    fs::path tmp = target;
    tmp += ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) return Status::failure(tmp.string() + ": cannot open for writing");
        out << gainProfileToJson(profile);
        out.flush();
        if (!out) return Status::failure(tmp.string() + ": write failed");
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        return Status::failure(path + ": cannot replace the file: " + ec.message());
    }
    return Status::success();
}

}  // namespace vgr
