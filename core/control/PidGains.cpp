#include "core/control/PidGains.h"

#include "core/common/AtomicFile.h"
#include "core/control/BuiltinGainProfiles.h"
#include "core/control/GainProfileJson.h"

namespace vgr {

Result<GainProfile> parseGainProfile(const std::string& jsonText, const std::string& sourceName) {
    auto doc = parseJsonText(jsonText, sourceName);
    if (!doc) return Result<GainProfile>::failure(doc.error());
    JsonProblems problems(sourceName);
    const auto profile = readGainProfile(doc.value(), "", problems);
    if (!profile) return Result<GainProfile>::failure(problems.joined());
    return *profile;
}

Result<GainProfile> loadGainProfileFile(const std::string& path) {
    auto text = readTextFile(path, "gain profile");
    if (!text) return Result<GainProfile>::failure(text.error());
    return parseGainProfile(text.value(), path);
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
    return gainProfileJson(profile).dump(2) + "\n";
}

Status saveGainProfileFile(const GainProfile& profile, const std::string& path) {
    return writeFileAtomically(path, gainProfileToJson(profile));
}

}  // namespace vgr
