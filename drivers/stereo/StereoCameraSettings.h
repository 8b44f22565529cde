#pragma once
// What a stereo camera driver is told: its source (two V4L2 devices, one side-by-side device,
// or two image sequences or videos), the size and rate asked of it, its calibration (or, for a
// source that is already rectified, its pinhole and baseline) and the matcher.
//
// URI forms (README, "A stereo camera"):
//   stereo:v4l2:/dev/video0,/dev/video2[?OPTIONS]
//   stereo:sbs:/dev/video0[?OPTIONS]          one device delivering left|right, 2W x H
//   stereo:files:LEFT_PATTERN,RIGHT_PATTERN[@FPS][?OPTIONS]
// OPTIONS, '&'-separated: size=WxH (of each image), fps=F, calibration=FILE,
// rectified=F,CX,CY,BASELINE_MM (the images are rectified already: no calibration needed),
// loop=0|1 (files: start again at the end; default 1).

#include "core/camera/Frame.h"
#include "core/common/JsonReader.h"
#include "core/common/Status.h"
#include "core/stereo/StereoMatcherSettings.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace vgr::stereo {

enum class StereoSourceKind { TwoDevices, SideBySide, Files };

struct StereoCameraSettings {
    StereoSourceKind kind = StereoSourceKind::TwoDevices;
    std::string left;   // device, image pattern (left%04d.png) or video; the sbs device
    std::string right;  // empty for side by side
    int width = 0;      // of each image; 0: what the source gives
    int height = 0;
    double fps = 0.0;  // devices: asked of them (0: their own); files: the playback rate (30)
    bool loop = true;  // files only
    std::string calibrationFile;
    std::optional<Intrinsics> rectified;  // already rectified, with this pinhole and baseline
    StereoMatcherSettings matcher;
    // A source that stops delivering is reported after this long, then reopened this often.
    double frameTimeoutS = 0.5;
    double reopenIntervalS = 1.0;

    std::string describeSource() const;
};

// Parses everything after "stereo:"; the message names the part at fault.
Result<StereoCameraSettings> parseStereoUri(const std::string& rest);

// A cell file's camera "settings" for a stereo camera: width, height, fps, loop,
// frameTimeoutS, reopenIntervalS and "rectified" {focalPx, cx, cy, baselineMm}. They override
// what the URI's options say.
void readStereoCameraSettings(JsonReader& reader, StereoCameraSettings& settings);
nlohmann::json stereoCameraSettingsJson(const StereoCameraSettings& settings);

}  // namespace vgr::stereo
