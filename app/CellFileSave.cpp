#include "app/CellFileSave.h"

#include "core/common/AtomicFile.h"
#include "core/common/JsonReader.h"
#include "core/stereo/StereoMatcherSettingsJson.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace vgr::app {

// Through the core's syncing helper rather than QSaveFile: Qt 6.4's QSaveFile takes a short
// write (a full disk, a file-size limit) for a complete one and commits the truncated file
// (test_app_atomic_files).
Status saveCellFile(const CellFile& cell, const std::string& path) {
    const Status s = writeFileAtomically(path, cellFileToJson(cell));
    if (!s) return Status::failure("cannot save the cell file: " + s.message());
    return s;
}

Status saveStereoMatcherIntoCellFile(const std::string& path,
                                     const stereo::StereoMatcherSettings& settings) {
    const auto fail = [&](const std::string& why) {
        return Status::failure("cannot save the stereo matcher into " + path + ": " + why);
    };
    if (Status s = validate(settings); !s) return fail(s.message());
    auto text = readTextFile(path, "cell file");
    if (!text) return fail(text.error());
    const std::string dir = std::filesystem::absolute(path).parent_path().string();
    if (auto before = parseCellFile(text.value(), path, dir); !before) return fail(before.error());
    // ordered_json: the operator's file keeps its keys where they were.
    nlohmann::ordered_json doc = nlohmann::ordered_json::parse(text.value(), nullptr, false);
    if (!doc.is_object()) return fail("the file is not a JSON object");
    doc["stereo_matcher"] =
        nlohmann::ordered_json::parse(stereo::matcherSettingsJson(settings).dump());
    const std::string updated = doc.dump(2) + "\n";
    if (auto after = parseCellFile(updated, path, dir); !after) return fail(after.error());
    if (Status s = writeFileAtomically(path, updated); !s) return fail(s.message());
    return Status::success();
}

}  // namespace vgr::app
