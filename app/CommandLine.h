#pragma once
// The vgr-operator command line, parsed and checked before anything starts.

#include <QStringList>

#include <optional>
#include <string>

namespace vgr::app {

enum class RunMode { Watch, Track, Contour, Step };

struct PixelPair {
    int x1 = 0, y1 = 0, x2 = 0, y2 = 0;
};

struct AppOptions {
    bool headless = false;
    bool listScenes = false;
    std::string scenario;  // built-in name or scene file; empty = remembered / default
    std::string driver;    // driver URI; overrides scenario when given
    std::string robot;     // robot driver URI (egm:HOST:PORT); the simulated camera rides on it
    RunMode mode = RunMode::Track;
    bool modeGiven = false;
    double durationS = 20.0;
    std::uint64_t seed = 1;
    std::optional<double> targetSpeedMmS;
    std::string gains = "default";
    std::string reportPath;
    std::string recordDir;
    std::string targetName;  // overrides the scene's default target
    std::string stepAxis = "x";
    std::optional<double> stepAmplitude;  // mm or degrees
    std::optional<double> standoffMm;
    // GUI testability
    std::optional<std::pair<int, int>> selectPx;
    std::optional<PixelPair> contourPx;
    std::string screenshotPath;
    std::optional<double> quitAfterS;
};

struct ParseOutcome {
    std::optional<AppOptions> options;  // empty: exit with `exitCode` after printing `message`
    int exitCode = 0;
    std::string message;
};

ParseOutcome parseCommandLine(const QStringList& arguments);
const char* toString(RunMode mode);

}  // namespace vgr::app
