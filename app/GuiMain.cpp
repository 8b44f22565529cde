#include "app/GuiMain.h"

#include "app/CellFile.h"
#include "app/CellSession.h"
#include "app/CellWindowController.h"
#include "app/ExitCode.h"
#include "app/ScenarioSetup.h"
#include "drivers/sim/Scene.h"
#include "ui/DriverDialog.h"
#include "ui/ImageView.h"
#include "ui/MainWindow.h"
#include "ui/ModeBar.h"
#include "ui/Theme.h"
#include "ui/UiSettings.h"

#include <QApplication>
#include <QMessageBox>
#include <QSettings>
#include <QTimer>

#include <cstdio>
#include <memory>

namespace vgr::app {

namespace {

// What the connect dialog offers: the built-in cells (each a cell file whose camera and arm
// are the simulated ones of its scene).
QStringList knownDriverUris() {
    QStringList uris;
    for (const auto& name : builtinCellNames()) uris << QString::fromStdString("cell:" + name);
    return uris;
}

// The clicks of --select and --contour, made through the window as an operator would, once
// the first frame is on screen.
void scheduleScriptedClicks(ui::MainWindow& window, OperatorSession* const* session,
                            const AppOptions& options) {
    auto* timer = new QTimer(&window);
    timer->setInterval(50);
    QObject::connect(timer, &QTimer::timeout, &window, [&window, session, options, timer] {
        if (*session == nullptr) return;
        const auto snap = (*session)->snapshot();
        if (!snap || !snap->frame) return;
        timer->stop();
        timer->deleteLater();
        if (options.selectPx) {
            window.modeBar()->setPickMode(ui::PickMode::Track);
            emit window.imageView()->pixelClicked(
                QPoint(options.selectPx->first, options.selectPx->second));
        }
        if (options.contourPx) {
            window.modeBar()->setPickMode(ui::PickMode::Contour);
            emit window.imageView()->pixelClicked(
                QPoint(options.contourPx->x1, options.contourPx->y1));
            emit window.imageView()->pixelClicked(
                QPoint(options.contourPx->x2, options.contourPx->y2));
            // The contour's 3D points are resolved on the next frame; then Start runs it.
            QTimer::singleShot(300, &window, [&window] { emit window.modeBar()->startClicked(); });
        }
    });
    timer->start();
}

}  // namespace

int runGui(const AppOptions& options) {
    auto* app = qobject_cast<QApplication*>(QCoreApplication::instance());
    if (app == nullptr) {
        std::fprintf(stderr, "vgr-operator: the window needs a display\n");
        return 1;
    }
    ui::applyOperatorTheme(*app);
    // The translations are installed by main() before the command line is parsed (Languages).
    QSettings store;
    const QStringList uris = knownDriverUris();
    const bool scripted = !options.screenshotPath.empty() || options.quitAfterS.has_value();

    // Which cell: the command line, else the remembered one (asked on a first start).
    QString uri;
    if (!options.cellPath.empty()) {
        uri = QString::fromStdString("cell:" + options.cellPath);
    } else if (!options.driver.empty()) {
        uri = QString::fromStdString(options.driver);
    } else if (!options.scenario.empty()) {
        uri = QString::fromStdString("sim:" + options.scenario);
    } else if (scripted) {
        uri = QString::fromStdString(std::string("sim:") + kDefaultScenario);
    } else {
        const auto chosen = ui::chooseDriverAtStartup(store, uris, false);
        if (!chosen) return 0;  // the operator cancelled
        uri = *chosen;
    }

    auto opened = CellSession::open(uri.toStdString(), options);
    if (!opened) {
        std::fprintf(stderr, "vgr-operator: %s\n", opened.error().c_str());
        if (scripted || !options.cellPath.empty()) return kExitBadInput;
        // The error itself comes from core/drivers, in English (a diagnostic text).
        QMessageBox::critical(
            nullptr, QStringLiteral("vgr-operator"),
            QCoreApplication::translate("GuiMain", "%1\n\nOpening the simulated cell instead.")
                .arg(QString::fromStdString(opened.error())));
        opened = CellSession::open(std::string("sim:") + kDefaultScenario, options);
        if (!opened) return kExitBadInput;
    }
    std::unique_ptr<CellSession> cell = std::move(opened).value();
    ui::MainWindow window(cell->session(), store, uris);
    CellWindowController controller(window, std::move(cell), options, [&window](const QString& e) {
        QMessageBox::warning(&window, "vgr-operator", e);
    });
    // The scripted clicks find the session through the controller, across cell changes.
    OperatorSession* current = &controller.cell()->session();
    window.resize(1500, 920);
    window.show();

    if (options.selectPx || options.contourPx) scheduleScriptedClicks(window, &current, options);
    if (options.quitAfterS) {
        QTimer::singleShot(static_cast<int>(*options.quitAfterS * 1000), &window, [&] {
            if (!options.screenshotPath.empty()) {
                window.refresh();
                if (!window.grab().save(QString::fromStdString(options.screenshotPath)))
                    std::fprintf(stderr, "vgr-operator: --screenshot: cannot write %s\n",
                                 options.screenshotPath.c_str());
            }
            window.close();
            QCoreApplication::quit();
        });
    } else if (!options.screenshotPath.empty()) {
        std::fprintf(stderr, "vgr-operator: --screenshot needs --quit-after SECONDS\n");
        return 2;
    }
    return app->exec();
}

}  // namespace vgr::app
