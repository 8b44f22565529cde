// vgr-operator: the operator window on the simulated cell by default, or a headless run.

#include "app/CommandLine.h"
#include "app/GuiMain.h"
#include "app/HandEyeCalibrationCommand.h"
#include "app/HeadlessRunner.h"
#include "app/StereoCalibrationCommand.h"
#include "drivers/sim/Scene.h"

#include <QApplication>
#include <QCoreApplication>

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
