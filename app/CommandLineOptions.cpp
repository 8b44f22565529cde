#include "app/CommandLineOptions.h"

#include "app/ExitCode.h"

#include <QCoreApplication>

#include <cstdio>
#include <cstdlib>

namespace vgr::app {

namespace {

constexpr const char* kWindow = QT_TRANSLATE_NOOP("CommandLine", "Window");
constexpr const char* kHeadless = QT_TRANSLATE_NOOP("CommandLine", "Headless runs");
constexpr const char* kCell = QT_TRANSLATE_NOOP("CommandLine", "Cell and drivers");
constexpr const char* kCalibration = QT_TRANSLATE_NOOP("CommandLine", "Calibration");
constexpr const char* kInfo = QT_TRANSLATE_NOOP("CommandLine", "Information");

// clang-format off
constexpr OptionSpec kOptions[] = {
    {"headless", nullptr, QT_TRANSLATE_NOOP("CommandLine", "Run without a window, on the simulated cell (or over a recording with --driver playback:DIR)."), kHeadless},
    {"list-scenes", nullptr, QT_TRANSLATE_NOOP("CommandLine", "Print the built-in scene names and exit."), kInfo},
    {"help-man", nullptr, QT_TRANSLATE_NOOP("CommandLine", "Print this help as a man page (roff) and exit."), kInfo},
    {"scenario", "NAME_OR_FILE", QT_TRANSLATE_NOOP("CommandLine", "Built-in scene name or scene JSON file."), kCell},
    {"cell", "FILE", QT_TRANSLATE_NOOP("CommandLine", "Cell file (JSON; resources/cells/README.md) or built-in cell name: the camera and robot drivers, mount, limits, gains and perception settings of the cell."), kCell},
    {"driver", "URI", QT_TRANSLATE_NOOP("CommandLine", "Driver URI: sim, sim:SCENE, playback:DIR, stereo:SOURCE (README)."), kCell},
    {"robot", "URI", QT_TRANSLATE_NOOP("CommandLine", "Robot driver URI: egm:HOST:PORT (ABB EGM; HOST is the controller, PORT the local UDP port). The simulated camera then renders from the pose that robot reports."), kCell},
    {"camera-mount", "FILE", QT_TRANSLATE_NOOP("CommandLine", "Camera mount (flange -> left camera) from a hand-eye calibration YAML."), kCell},
    {"gains", "PROFILE", QT_TRANSLATE_NOOP("CommandLine", "Gain profile: built-in name or JSON file."), kCell},
    {"realtime", nullptr, QT_TRANSLATE_NOOP("CommandLine", "Headless: run in real time, the simulated arm and camera on their own threads, as a run with --robot is (the figures to compare it with), instead of in lockstep."), kHeadless},
    {"soak", "S", QT_TRANSLATE_NOOP("CommandLine", "Headless and real time: run the threaded runtime (tracker and control threads) for S seconds tracking the scene's target, then print and report memory, frames, control ticks, tick jitter and latencies."), kHeadless},
    {"mode", "MODE", QT_TRANSLATE_NOOP("CommandLine", "Headless mode: track, contour, step or watch."), kHeadless},
    {"duration", "S", QT_TRANSLATE_NOOP("CommandLine", "Simulated seconds to run (headless)."), kHeadless},
    {"seed", "N", QT_TRANSLATE_NOOP("CommandLine", "Random seed of the simulated cell."), kHeadless},
    {"target-speed", "MM_PER_S", QT_TRANSLATE_NOOP("CommandLine", "Speed of the scene's moving target."), kHeadless},
    {"report", "FILE", QT_TRANSLATE_NOOP("CommandLine", "Write the run's JSON report to FILE."), kHeadless},
    {"record", "DIR", QT_TRANSLATE_NOOP("CommandLine", "Record the frames seen into a new folder DIR."), kHeadless},
    {"target", "NAME", QT_TRANSLATE_NOOP("CommandLine", "Track this scene object instead of the default."), kHeadless},
    {"step-axis", "AXIS", QT_TRANSLATE_NOOP("CommandLine", "Step test axis: x y z roll pitch yaw."), kHeadless},
    {"step-amplitude", "A", QT_TRANSLATE_NOOP("CommandLine", "Step amplitude, mm (x y z) or degrees."), kHeadless},
    {"standoff", "MM", QT_TRANSLATE_NOOP("CommandLine", "Set distance camera to target, mm."), kHeadless},
    {"contour", "X1,Y1:X2,Y2", QT_TRANSLATE_NOOP("CommandLine", "Contour start and end pixels."), kHeadless},
    {"select", "X,Y", QT_TRANSLATE_NOOP("CommandLine", "Click the image at pixel X,Y (the window; headless, the first frame of a playback)."), kWindow},
    {"screenshot", "FILE", QT_TRANSLATE_NOOP("CommandLine", "Save the window to FILE (PNG) when --quit-after ends the run."), kWindow},
    {"quit-after", "S", QT_TRANSLATE_NOOP("CommandLine", "Close the window after S seconds."), kWindow},
    {"language", "CODE", QT_TRANSLATE_NOOP("CommandLine", "Language of the window and of this help: en, de or zh_CN (a translation in share/vgr-operator/translations counts too). Default: the choice in View > Language, else the system's."), kWindow},
    {"calibrate-stereo", "DIR", QT_TRANSLATE_NOOP("CommandLine", "Calibrate the stereo pair from the board images in DIR (left-NNNN.png and right-NNNN.png, or sub-folders left/ and right/), then exit. Needs --board, --square and --output."), kCalibration},
    {"calibrate-hand-eye", nullptr, QT_TRANSLATE_NOOP("CommandLine", "Calibrate the camera mount (flange -> left camera) on the simulated cell of --scenario: visit the generated poses, solve with all five methods, write the mount YAML that --camera-mount reads, then exit. Needs --board, --square and --output."), kCalibration},
    {"board", "COLSxROWS", QT_TRANSLATE_NOOP("CommandLine", "Calibration board: inner corners (chessboard) or squares (ChArUco), e.g. 9x6."), kCalibration},
    {"square", "MM", QT_TRANSLATE_NOOP("CommandLine", "Side of the board's squares."), kCalibration},
    {"charuco-marker", "MM", QT_TRANSLATE_NOOP("CommandLine", "The board is a ChArUco board (DICT_5X5_100) with markers this big."), kCalibration},
    {"output", "FILE", QT_TRANSLATE_NOOP("CommandLine", "Calibration YAML file to write."), kCalibration},
    {"fix-intrinsics", "FILE", QT_TRANSLATE_NOOP("CommandLine", "Keep K1, D1, K2, D2 of this calibration file; solve R and T only."), kCalibration},
    {"stereo", "FILE", QT_TRANSLATE_NOOP("CommandLine", "Hand-eye: the left camera of this stereo calibration (else calibrated anew)."), kCalibration},
    {"poses", "N", QT_TRANSLATE_NOOP("CommandLine", "Hand-eye: poses to visit, 12 to 20 (16)."), kCalibration},
};
// clang-format on

QString translated(const char* text) { return QCoreApplication::translate("CommandLine", text); }

// roff: a leading dot or quote would be a request; backslashes and dashes are escaped.
std::string roff(std::string_view text) {
    std::string out;
    for (char c : text) {
        if (c == '\\')
            out += "\\e";
        else if (c == '-')
            out += "\\-";
        else
            out += c;
    }
    if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out.insert(0, "\\&");
    return out;
}

}  // namespace

std::span<const OptionSpec> commandLineOptions() { return kOptions; }

const OptionSpec& commandLineOption(std::string_view name) {
    for (const OptionSpec& o : kOptions)
        if (name == o.name) return o;
    std::fprintf(stderr, "vgr-operator: option table has no '%.*s'\n", int(name.size()),
                 name.data());
    std::abort();
}

QCommandLineOption toQtOption(const OptionSpec& spec) {
    const QString name = QString::fromLatin1(spec.name);
    return spec.valueName ? QCommandLineOption(name, translated(spec.description),
                                               QString::fromLatin1(spec.valueName))
                          : QCommandLineOption(name, translated(spec.description));
}

QString applicationDescription() {
    return QCoreApplication::translate(
        "CommandLine",
        "Operator application for a vision-guided robot: a stereo camera on the flange of a "
        "6-axis arm tracks a clicked target or follows a surface contour.\n"
        "Without options it opens the operator window on the simulated cell.");
}

std::string manPage(const std::string& version) {
    std::string m;
    m += ".TH VGR\\-OPERATOR 1 \"\" \"vgr-operator " + roff(version) + "\" \"User Commands\"\n";
    m += ".SH NAME\nvgr\\-operator \\- operator application for vision\\-guided robots\n";
    m += ".SH SYNOPSIS\n.B vgr\\-operator\n[\\fIOPTION\\fR]...\n";
    m += ".SH DESCRIPTION\n";
    m += roff(
        "A stereo camera on the flange of a 6-axis arm gives an organized point cloud. The "
        "operator sees the left image and the cloud, clicks a target, and the robot follows it "
        "in six degrees of freedom; or clicks a start and an end point, and the robot follows the "
        "surface contour between them. Six PID loops drive the robot; a tuning panel records "
        "step responses and proposes gains. Without options the operator window opens on the "
        "built-in simulated cell, so everything works without hardware.\n");
    m += ".PP\nEvery robot command passes the safety limiter (workspace, speed, acceleration and "
         "step limits); stale camera data or robot state holds the robot.\n";
    m += ".SH OPTIONS\n.TP\n.BR \\-h \", \" \\-\\-help\nPrint the options and exit.\n";
    m += ".TP\n.BR \\-v \", \" \\-\\-version\nPrint the version and exit.\n";
    for (const char* section : {kInfo, kCell, kHeadless, kWindow, kCalibration}) {
        m += ".SS " + roff(section) + "\n";
        for (const OptionSpec& o : kOptions) {
            if (o.section != section) continue;
            m += ".TP\n.B \\-\\-" + roff(o.name);
            if (o.valueName) m += std::string(" \\fI") + roff(o.valueName) + "\\fR";
            m += "\n" + roff(o.description) + "\n";
        }
    }
    m += ".SH EXIT STATUS\n";
    for (const ExitCodeMeaning& e : kExitCodeMeanings)
        m += ".TP\n.B " + std::to_string(e.code) + "\n" + roff(e.meaning) + "\n";
    m += ".SH FILES\n.TP\n.I ~/.config/vgr/vgr\\-operator.conf\n"
         "The window's remembered settings: the cell, the recent cell files, the layout, the "
         "language.\n";
    m += ".TP\n.I /usr/share/vgr\\-operator/translations\n"
         "The window's translations (vgr\\-operator_LANG.qm), read before the built\\-in ones: "
         "an updated one can be put here.\n";
    m += ".SH EXAMPLES\n.nf\n"
         "vgr\\-operator \\-\\-cell paper\\-tracking\n"
         "vgr\\-operator \\-\\-headless \\-\\-scenario paper\\-tracking \\-\\-duration 60 "
         "\\-\\-report track.json\n"
         "vgr\\-operator \\-\\-headless \\-\\-driver playback:rec \\-\\-mode watch "
         "\\-\\-select 320,240 \\-\\-report watch.json\n"
         ".fi\n";
    return m;
}

}  // namespace vgr::app
