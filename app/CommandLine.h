#pragma once
// The vgr-operator command line, parsed and checked before anything starts.

#include <QStringList>

#include <cstdint>
#include <optional>
#include <string>

namespace vgr::app {

enum class RunMode { Watch, Track, Contour, Step };

struct PixelPair {
    int x1 = 0, y1 = 0, x2 = 0, y2 = 0;
};

// --board, --square, --charuco-marker: the calibration board.
struct BoardOptions {
    int cols = 0, rows = 0;  // chessboard: inner corners; ChArUco: squares
    double squareMm = 0.0;
    std::optional<double> charucoMarkerMm;  // given: the board is a ChArUco board
};

// --calibrate-stereo: calibrate a stereo pair from a folder of board images, then exit.
struct StereoCalibrationOptions {
    std::string imageDir;
    BoardOptions board;
    std::string outputPath;
    std::string fixIntrinsicsFrom;  // a calibration file whose K1, D1, K2, D2 are kept
};

// --calibrate-hand-eye: visit the generated poses on the simulated cell, solve the camera
// mount with all five methods, write the mount YAML, then exit.
struct HandEyeCalibrationOptions {
    std::string scenario;  // built-in name or scene file
    BoardOptions board;
    std::string outputPath;
    // A stereo calibration whose left camera is used; empty: the stereo pair is calibrated
    // from the views the poses give.
    std::string stereoCalibrationPath;
    int poseCount = 16;
    std::uint64_t seed = 1;
};

struct AppOptions {
    bool headless = false;
    bool listScenes = false;
    std::optional<StereoCalibrationOptions> calibrateStereo;
    std::optional<HandEyeCalibrationOptions> calibrateHandEye;
    std::string cellPath;   // --cell: a cell file or built-in cell name; names both drivers
    std::string scenario;   // built-in name or scene file; empty = remembered / default
    std::string driver;     // driver URI; overrides scenario when given
    std::string robot;      // robot driver URI (egm:HOST:PORT); the simulated camera rides on it
    bool realtime = false;  // headless on the cell's own threads and clock, as --robot runs
    // The window's simulated cell on the simulated clock (PacedLockstepRuntime): in lockstep,
    // never ahead of the wall clock, slower instead of dropping frames on a busy machine.
    bool simulatedClock = false;
    // On the simulated clock: wall seconds per simulated second (1: never ahead of real time).
    double simulatedClockSlowdown = 1.0;
    std::optional<double> soakS;  // --soak: the threaded runtime for this long, measured
    RunMode mode = RunMode::Track;
    bool modeGiven = false;
    double durationS = 20.0;
    std::uint64_t seed = 1;
    std::optional<double> targetSpeedMmS;
    std::string gains;  // --gains: overrides the cell's profile; empty: the cell's
    std::string reportPath;
    std::string recordDir;
    std::string targetName;  // overrides the scene's default target
    std::string stepAxis = "x";
    std::optional<double> stepAmplitude;  // mm or degrees
    std::optional<double> standoffMm;
    std::string cameraMountPath;  // hand-eye YAML: the loops command the camera through it
    // GUI testability
    std::optional<std::pair<int, int>> selectPx;
    std::optional<PixelPair> contourPx;
    std::string screenshotPath;
    std::optional<double> quitAfterS;
    std::string language;  // --language: installed by main() before parsing; empty: not given
};

struct ParseOutcome {
    std::optional<AppOptions> options;  // empty: exit with `exitCode` after printing `message`
    int exitCode = 0;
    std::string message;
};

ParseOutcome parseCommandLine(const QStringList& arguments);
const char* toString(RunMode mode);

}  // namespace vgr::app
