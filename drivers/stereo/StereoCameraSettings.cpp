#include "drivers/stereo/StereoCameraSettings.h"

#include <cstdlib>
#include <sstream>
#include <vector>

namespace vgr::stereo {

namespace {

std::vector<std::string> split(const std::string& s, char separator) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(s);
    while (std::getline(in, part, separator)) parts.push_back(part);
    if (!s.empty() && s.back() == separator) parts.emplace_back();
    return parts;
}

// A whole string as a number, or nothing.
std::optional<double> number(const std::string& s) {
    if (s.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) return std::nullopt;
    return v;
}

Status applyOption(const std::string& key, const std::string& value, StereoCameraSettings& s) {
    const auto bad = [&](const std::string& what) {
        return Status::failure("option " + key + "=" + value + ": " + what);
    };
    if (key == "size") {
        const auto wh = split(value, 'x');
        const auto w = wh.size() == 2 ? number(wh[0]) : std::nullopt;
        const auto h = wh.size() == 2 ? number(wh[1]) : std::nullopt;
        if (!w || !h || *w < 16 || *h < 16 || *w > 8192 || *h > 8192)
            return bad("expected WIDTHxHEIGHT of each image, 16 to 8192, e.g. size=640x480");
        s.width = static_cast<int>(*w);
        s.height = static_cast<int>(*h);
    } else if (key == "fps") {
        const auto f = number(value);
        if (!f || !(*f > 0.0 && *f <= 1000.0)) return bad("expected a rate in (0, 1000]");
        s.fps = *f;
    } else if (key == "calibration") {
        if (value.empty()) return bad("give the calibration file");
        s.calibrationFile = value;
    } else if (key == "rectified") {
        const auto parts = split(value, ',');
        std::vector<double> v;
        for (const auto& p : parts)
            if (auto n = number(p)) v.push_back(*n);
        if (parts.size() != 4 || v.size() != 4 || !(v[0] > 0.0) || !(v[3] > 0.0))
            return bad(
                "expected FOCAL_PX,CX,CY,BASELINE_MM of the rectified left camera, "
                "focal and baseline > 0");
        Intrinsics k;
        k.fx = k.fy = v[0];
        k.cx = v[1];
        k.cy = v[2];
        k.baselineMm = v[3];
        s.rectified = k;
    } else if (key == "loop") {
        if (value != "0" && value != "1") return bad("expected 0 or 1");
        s.loop = value == "1";
    } else {
        return Status::failure("unknown option '" + key +
                               "' (known: size, fps, calibration, rectified, loop)");
    }
    return Status::success();
}

}  // namespace

std::string StereoCameraSettings::describeSource() const {
    switch (kind) {
        case StereoSourceKind::TwoDevices:
            return "stereo pair " + left + " + " + right;
        case StereoSourceKind::SideBySide:
            return "side-by-side stereo device " + left;
        case StereoSourceKind::Files:
            return "stereo image files " + left + " + " + right;
    }
    return left;
}

Result<StereoCameraSettings> parseStereoUri(const std::string& rest) {
    using R = Result<StereoCameraSettings>;
    const std::string usage =
        " (expected v4l2:LEFT_DEVICE,RIGHT_DEVICE, sbs:DEVICE or files:LEFT_PATTERN,"
        "RIGHT_PATTERN[@FPS], then ?OPTIONS)";
    StereoCameraSettings s;
    const auto question = rest.find('?');
    const std::string source = rest.substr(0, question);
    const std::string options = question == std::string::npos ? "" : rest.substr(question + 1);
    const auto colon = source.find(':');
    if (colon == std::string::npos) return R::failure("no source kind" + usage);
    const std::string kind = source.substr(0, colon);
    std::string where = source.substr(colon + 1);
    if (kind == "v4l2" || kind == "files") {
        s.kind = kind == "v4l2" ? StereoSourceKind::TwoDevices : StereoSourceKind::Files;
        if (kind == "files") {
            if (const auto at = where.rfind('@'); at != std::string::npos) {
                const auto f = number(where.substr(at + 1));
                if (!f || !(*f > 0.0 && *f <= 1000.0))
                    return R::failure("'@" + where.substr(at + 1) +
                                      "': the playback rate must be in (0, 1000]");
                s.fps = *f;
                where = where.substr(0, at);
            }
        }
        const auto parts = split(where, ',');
        if (parts.size() != 2 || parts[0].empty() || parts[1].empty())
            return R::failure("'" + where +
                              "': give the left and the right source, separated "
                              "by a comma" +
                              usage);
        s.left = parts[0];
        s.right = parts[1];
    } else if (kind == "sbs") {
        if (where.empty() || where.find(',') != std::string::npos)
            return R::failure("'" + where + "': give one side-by-side device" + usage);
        s.kind = StereoSourceKind::SideBySide;
        s.left = where;
    } else {
        return R::failure("unknown source kind '" + kind + "'" + usage);
    }
    if (!options.empty()) {
        for (const std::string& option : split(options, '&')) {
            const auto eq = option.find('=');
            if (eq == std::string::npos)
                return R::failure("option '" + option + "': expected KEY=VALUE");
            if (Status st = applyOption(option.substr(0, eq), option.substr(eq + 1), s); !st)
                return R::failure(st.message());
        }
    }
    if (s.kind == StereoSourceKind::Files && s.fps == 0.0) s.fps = 30.0;
    return s;
}

void readStereoCameraSettings(JsonReader& r, StereoCameraSettings& s) {
    if (r.has("width") || r.has("height")) {
        s.width = r.integer("width", s.width, NumberRange::closed(16, 8192), true);
        s.height = r.integer("height", s.height, NumberRange::closed(16, 8192), true);
    }
    s.fps = r.number("fps", s.fps, {0.0, 1000.0, true, false});
    s.loop = r.boolean("loop", s.loop);
    s.frameTimeoutS = r.number("frameTimeoutS", s.frameTimeoutS, {0.0, 60.0, true, false});
    s.reopenIntervalS = r.number("reopenIntervalS", s.reopenIntervalS, {0.0, 600.0, true, false});
    if (const nlohmann::json* node = r.child("rectified");
        node && JsonReader::expectObject(*node, r.childPath("rectified"), r.errors())) {
        JsonReader k(*node, r.childPath("rectified"), r.errors());
        Intrinsics pinhole;
        pinhole.fx = pinhole.fy = k.number("focalPx", 0.0, NumberRange::positive(), true);
        pinhole.cx = k.number("cx", 0.0, NumberRange::any(), true);
        pinhole.cy = k.number("cy", 0.0, NumberRange::any(), true);
        pinhole.baselineMm = k.number("baselineMm", 0.0, NumberRange::positive(), true);
        k.rejectUnknownKeys();
        s.rectified = pinhole;
    }
}

nlohmann::json stereoCameraSettingsJson(const StereoCameraSettings& s) {
    nlohmann::json out = nlohmann::json::object();
    if (s.width > 0) {
        out["width"] = s.width;
        out["height"] = s.height;
    }
    if (s.fps > 0.0) out["fps"] = s.fps;
    if (s.kind == StereoSourceKind::Files) out["loop"] = s.loop;
    out["frameTimeoutS"] = s.frameTimeoutS;
    out["reopenIntervalS"] = s.reopenIntervalS;
    if (s.rectified)
        out["rectified"] = {{"focalPx", s.rectified->fx},
                            {"cx", s.rectified->cx},
                            {"cy", s.rectified->cy},
                            {"baselineMm", s.rectified->baselineMm}};
    return out;
}

}  // namespace vgr::stereo
