#include "app/CommandLine.h"

#include "app/CommandLineOptions.h"

#include <QCommandLineParser>
#include <QRegularExpression>

#include <cmath>

namespace vgr::app {

const char* toString(RunMode mode) {
    switch (mode) {
        case RunMode::Watch:
            return "watch";
        case RunMode::Track:
            return "track";
        case RunMode::Contour:
            return "contour";
        case RunMode::Step:
            return "step";
    }
    return "?";
}

namespace {

ParseOutcome fail(const QString& message) {
    return ParseOutcome{
        std::nullopt, 2,
        ("vgr-operator: " + message + "\nTry 'vgr-operator --help'.").toStdString()};
}

std::optional<double> toNumber(const QString& text) {
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<std::pair<int, int>> toPixel(const QString& text) {
    static const QRegularExpression re(QStringLiteral("^\\s*(\\d+)\\s*,\\s*(\\d+)\\s*$"));
    const auto m = re.match(text);
    if (!m.hasMatch()) return std::nullopt;
    return std::pair{m.captured(1).toInt(), m.captured(2).toInt()};
}

}  // namespace

ParseOutcome parseCommandLine(const QStringList& arguments) {
    QCommandLineParser p;
    p.setApplicationDescription(applicationDescription());
    p.addHelpOption();
    p.addVersionOption();
    // Every option of the table, in its order: --help lists them all, as the man page does.
    for (const OptionSpec& spec : commandLineOptions()) p.addOption(toQtOption(spec));
    const auto option = [](const char* name) { return toQtOption(commandLineOption(name)); };
    const QCommandLineOption headless = option("headless");
    const QCommandLineOption listScenes = option("list-scenes");
    const QCommandLineOption helpMan = option("help-man");
    const QCommandLineOption scenario = option("scenario");
    const QCommandLineOption cell = option("cell");
    const QCommandLineOption driver = option("driver");
    const QCommandLineOption robot = option("robot");
    const QCommandLineOption realtime = option("realtime");
    const QCommandLineOption soak = option("soak");
    const QCommandLineOption mode = option("mode");
    const QCommandLineOption duration = option("duration");
    const QCommandLineOption seed = option("seed");
    const QCommandLineOption targetSpeed = option("target-speed");
    const QCommandLineOption gains = option("gains");
    const QCommandLineOption report = option("report");
    const QCommandLineOption record = option("record");
    const QCommandLineOption target = option("target");
    const QCommandLineOption stepAxis = option("step-axis");
    const QCommandLineOption stepAmplitude = option("step-amplitude");
    const QCommandLineOption standoff = option("standoff");
    const QCommandLineOption select = option("select");
    const QCommandLineOption contour = option("contour");
    const QCommandLineOption screenshot = option("screenshot");
    const QCommandLineOption quitAfter = option("quit-after");
    const QCommandLineOption language = option("language");
    const QCommandLineOption calibrateStereo = option("calibrate-stereo");
    const QCommandLineOption board = option("board");
    const QCommandLineOption square = option("square");
    const QCommandLineOption charucoMarker = option("charuco-marker");
    const QCommandLineOption output = option("output");
    const QCommandLineOption fixIntrinsics = option("fix-intrinsics");
    const QCommandLineOption cameraMount = option("camera-mount");
    const QCommandLineOption calibrateHandEye = option("calibrate-hand-eye");
    const QCommandLineOption stereoCalibration = option("stereo");
    const QCommandLineOption poses = option("poses");

    if (!p.parse(arguments)) return fail(p.errorText());
    if (p.isSet("help")) return ParseOutcome{std::nullopt, 0, p.helpText().toStdString()};
    if (p.isSet(helpMan)) return ParseOutcome{std::nullopt, 0, manPage(VGR_VERSION)};
    if (p.isSet("version")) return ParseOutcome{std::nullopt, 0, "vgr-operator " VGR_VERSION};
    if (!p.positionalArguments().isEmpty())
        return fail("unexpected argument '" + p.positionalArguments().first() + "'");

    AppOptions o;
    // The board's options, for either calibration command.
    const auto parseBoard = [&](const char* command,
                                BoardOptions& b) -> std::optional<ParseOutcome> {
        if (!p.isSet(board) || !p.isSet(square) || !p.isSet(output))
            return fail(QString("--%1 needs --board COLSxROWS, --square MM and --output FILE")
                            .arg(command));
        static const QRegularExpression boardRe(QStringLiteral("^(\\d{1,3})[xX](\\d{1,3})$"));
        const auto m = boardRe.match(p.value(board).trimmed());
        if (!m.hasMatch())
            return fail("--board '" + p.value(board) + "': expected COLSxROWS, e.g. 9x6");
        b.cols = m.captured(1).toInt();
        b.rows = m.captured(2).toInt();
        const auto mm = toNumber(p.value(square));
        if (!mm || *mm <= 0.0 || *mm > 1000.0)
            return fail("--square '" + p.value(square) +
                        "': expected the square size in mm, above 0 and at most 1000");
        b.squareMm = *mm;
        if (p.isSet(charucoMarker)) {
            const auto marker = toNumber(p.value(charucoMarker));
            if (!marker || *marker <= 0.0 || *marker >= b.squareMm)
                return fail("--charuco-marker '" + p.value(charucoMarker) +
                            "': expected the marker size in mm, above 0 and below --square");
            b.charucoMarkerMm = marker;
        }
        return std::nullopt;
    };
    const bool anyCalibrationOption = p.isSet(board) || p.isSet(square) || p.isSet(charucoMarker) ||
                                      p.isSet(output) || p.isSet(fixIntrinsics) ||
                                      p.isSet(stereoCalibration) || p.isSet(poses);
    if (p.isSet(calibrateStereo) && p.isSet(calibrateHandEye))
        return fail("--calibrate-stereo and --calibrate-hand-eye: choose one");
    if (p.isSet(calibrateStereo)) {
        StereoCalibrationOptions c;
        c.imageDir = p.value(calibrateStereo).toStdString();
        if (auto bad = parseBoard("calibrate-stereo", c.board)) return *bad;
        if (p.isSet(stereoCalibration) || p.isSet(poses))
            return fail("--stereo and --poses are for --calibrate-hand-eye");
        c.outputPath = p.value(output).toStdString();
        c.fixIntrinsicsFrom = p.value(fixIntrinsics).toStdString();
        o.calibrateStereo = c;
    } else if (p.isSet(calibrateHandEye)) {
        HandEyeCalibrationOptions c;
        if (!p.isSet(scenario))
            return fail("--calibrate-hand-eye needs --scenario SCENE (a scene with a board)");
        c.scenario = p.value(scenario).toStdString();
        if (auto bad = parseBoard("calibrate-hand-eye", c.board)) return *bad;
        if (p.isSet(fixIntrinsics))
            return fail(
                "--fix-intrinsics is for --calibrate-stereo; --stereo FILE gives the "
                "hand-eye calibration its camera");
        c.outputPath = p.value(output).toStdString();
        c.stereoCalibrationPath = p.value(stereoCalibration).toStdString();
        if (p.isSet(poses)) {
            bool ok = false;
            c.poseCount = p.value(poses).toInt(&ok);
            if (!ok || c.poseCount < 12 || c.poseCount > 20)
                return fail("--poses '" + p.value(poses) + "': expected 12 to 20");
        }
        if (p.isSet(seed)) {
            bool ok = false;
            c.seed = p.value(seed).toULongLong(&ok);
            if (!ok) return fail("--seed '" + p.value(seed) + "': expected a whole number ≥ 0");
        }
        o.calibrateHandEye = c;
    } else if (anyCalibrationOption) {
        return fail(
            "--board, --square, --charuco-marker, --output and --fix-intrinsics are for "
            "--calibrate-stereo; --stereo and --poses for --calibrate-hand-eye");
    }
    o.headless = p.isSet(headless);
    o.listScenes = p.isSet(listScenes);
    o.cellPath = p.value(cell).toStdString();
    if (p.isSet(cell) && o.cellPath.empty()) return fail("--cell: give the cell file");
    if (p.isSet(cell) && (p.isSet(scenario) || p.isSet(driver) || p.isSet(robot)))
        return fail("--cell names the camera and the robot; drop --scenario, --driver and --robot");
    o.scenario = p.value(scenario).toStdString();
    o.driver = p.value(driver).toStdString();
    o.robot = p.value(robot).toStdString();
    o.realtime = p.isSet(realtime) || !o.robot.empty();
    if (p.isSet(realtime) && !o.headless) return fail("--realtime is for --headless runs");
    if (p.isSet(soak)) {
        const auto v = toNumber(p.value(soak));
        if (!v || *v <= 0.0 || *v > 7.0 * 86400.0)
            return fail("--soak '" + p.value(soak) + "': expected seconds above 0, at most a week");
        if (!o.headless || !p.isSet(realtime))
            return fail("--soak runs the real-time runtime: give --headless --realtime");
        o.soakS = v;
    }
    if (!o.robot.empty() && o.robot.rfind("egm:", 0) != 0)
        return fail("--robot '" + p.value(robot) + "': expected egm:HOST:PORT");
    if (p.isSet(mode)) {
        const QString m = p.value(mode);
        o.modeGiven = true;
        if (m == "track")
            o.mode = RunMode::Track;
        else if (m == "contour")
            o.mode = RunMode::Contour;
        else if (m == "step")
            o.mode = RunMode::Step;
        else if (m == "watch")
            o.mode = RunMode::Watch;
        else
            return fail("--mode '" + m + "': expected track, contour, step or watch");
    }
    auto positive = [&](const QCommandLineOption& opt, double max,
                        std::optional<double>& out) -> std::optional<ParseOutcome> {
        if (!p.isSet(opt)) return std::nullopt;
        const auto v = toNumber(p.value(opt));
        if (!v || *v <= 0.0 || *v > max)
            return fail("--" + opt.names().first() + " '" + p.value(opt) +
                        "': expected a number above 0 and at most " + QString::number(max));
        out = v;
        return std::nullopt;
    };
    std::optional<double> d;
    if (auto f = positive(duration, 3600.0, d)) return *f;
    if (d) o.durationS = *d;
    if (auto f = positive(targetSpeed, 2000.0, o.targetSpeedMmS)) return *f;
    if (auto f = positive(standoff, 2000.0, o.standoffMm)) return *f;
    if (auto f = positive(quitAfter, 3600.0, o.quitAfterS)) return *f;
    if (p.isSet(stepAmplitude)) {
        const auto v = toNumber(p.value(stepAmplitude));
        if (!v || *v == 0.0 || std::abs(*v) > 300.0)
            return fail("--step-amplitude '" + p.value(stepAmplitude) +
                        "': expected a non-zero number within ±300");
        o.stepAmplitude = v;
    }
    if (p.isSet(seed)) {
        bool ok = false;
        o.seed = p.value(seed).toULongLong(&ok);
        if (!ok) return fail("--seed '" + p.value(seed) + "': expected a whole number ≥ 0");
    }
    if (p.isSet(gains)) o.gains = p.value(gains).toStdString();
    o.reportPath = p.value(report).toStdString();
    o.recordDir = p.value(record).toStdString();
    o.cameraMountPath = p.value(cameraMount).toStdString();
    o.targetName = p.value(target).toStdString();
    if (p.isSet(stepAxis)) {
        const QString a = p.value(stepAxis);
        static const QStringList axes{"x", "y", "z", "roll", "pitch", "yaw"};
        if (!axes.contains(a))
            return fail("--step-axis '" + a + "': expected one of " + axes.join(", "));
        o.stepAxis = a.toStdString();
    }
    if (p.isSet(select)) {
        o.selectPx = toPixel(p.value(select));
        if (!o.selectPx) return fail("--select '" + p.value(select) + "': expected X,Y in pixels");
    }
    if (p.isSet(contour)) {
        const QStringList parts = p.value(contour).split(':');
        const auto a = parts.size() == 2 ? toPixel(parts[0]) : std::nullopt;
        const auto b = parts.size() == 2 ? toPixel(parts[1]) : std::nullopt;
        if (!a || !b)
            return fail("--contour '" + p.value(contour) + "': expected X1,Y1:X2,Y2 in pixels");
        o.contourPx = PixelPair{a->first, a->second, b->first, b->second};
    }
    o.screenshotPath = p.value(screenshot).toStdString();
    if (p.isSet(language)) {
        // main() installed its translations already; here only its form is checked.
        static const QRegularExpression code(QStringLiteral("^[a-z]{2,3}(_[A-Z][A-Za-z]{1,3})?$"));
        if (!code.match(p.value(language)).hasMatch())
            return fail("--language '" + p.value(language) +
                        "': expected a language code such as en, de or zh_CN");
        o.language = p.value(language).toStdString();
    }

    const bool playback = o.driver.rfind("playback:", 0) == 0;
    if (o.headless && !o.screenshotPath.empty())
        return fail("--screenshot needs the window; drop --headless");
    if (o.headless && o.selectPx && !playback)
        return fail(
            "--select with --headless is for a playback (--driver playback:DIR); a simulated "
            "run selects its scene's target");
    if (!o.headless && (!o.reportPath.empty() || o.modeGiven))
        return fail("--report and --mode are for --headless runs");
    return ParseOutcome{std::move(o), 0, {}};
}

}  // namespace vgr::app
