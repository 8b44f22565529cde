// vgr-operator: the operator window on the simulated cell by default, or a headless run.

#include "app/CommandLine.h"
#include "app/GuiMain.h"
#include "app/HandEyeCalibrationCommand.h"
#include "app/HeadlessRunner.h"
#include "app/StereoCalibrationCommand.h"
#include "drivers/sim/Scene.h"
#include "ui/Languages.h"

#include <QApplication>
#include <QCoreApplication>
#include <QSettings>

#include <cstdio>
#include <cstring>
#include <memory>

namespace {

// The window needs a QApplication (and a display); everything else must run without one.
bool needsWindow(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        for (const char* flag :
             {"--headless", "--list-scenes", "--calibrate-stereo", "--calibrate-hand-eye", "--help",
              "-h", "--version", "-v", "--help-all", "--help-man"})
            if (std::strcmp(argv[i], flag) == 0) return false;
    }
    return true;
}

// --language CODE (or --language=CODE) before the parser runs: the parser's --help is to speak
// it; parseCommandLine checks the value. Without it, the window's remembered choice (View →
// Language), else the system's language (empty).
QString requestedLanguage(const QStringList& arguments) {
    for (int i = 1; i < arguments.size(); ++i) {
        if (arguments[i] == QLatin1String("--language") && i + 1 < arguments.size())
            return arguments[i + 1];
        if (arguments[i].startsWith(QLatin1String("--language=")))
            return arguments[i].section('=', 1);
    }
    return vgr::ui::savedLanguage(QSettings());
}

}  // namespace

int main(int argc, char** argv) {
    std::unique_ptr<QCoreApplication> qtApp;
    if (needsWindow(argc, argv))
        qtApp = std::make_unique<QApplication>(argc, argv);
    else
        qtApp = std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setOrganizationName("vgr");
    QCoreApplication::setApplicationName("vgr-operator");
    QCoreApplication::setApplicationVersion(VGR_VERSION);

    (void)vgr::ui::installTranslations(requestedLanguage(qtApp->arguments()));

    const vgr::app::ParseOutcome parsed = vgr::app::parseCommandLine(qtApp->arguments());
    if (!parsed.options) {
        std::fprintf(parsed.exitCode == 0 ? stdout : stderr, "%s\n", parsed.message.c_str());
        return parsed.exitCode;
    }
    const vgr::app::AppOptions& options = *parsed.options;
    if (options.listScenes) {
        for (const auto& name : vgr::sim::builtinSceneNames()) std::printf("%s\n", name.c_str());
        return 0;
    }
    if (options.calibrateStereo) return vgr::app::runStereoCalibration(*options.calibrateStereo);
    if (options.calibrateHandEye) return vgr::app::runHandEyeCalibration(*options.calibrateHandEye);
    if (options.headless) return vgr::app::runHeadless(options);
    return vgr::app::runGui(options);
}
