#include "app/StereoTabBinding.h"

#include "app/CellFileSave.h"
#include "ui/CellMenu.h"
#include "ui/StereoTab.h"

#include <QAction>
#include <QtConcurrent/QtConcurrentRun>

namespace vgr::app {

QString cellFilePathOf(const CellSession& cell) {
    const std::string& uri = cell.uri();
    const bool fromFile =
        uri.rfind("cell:", 0) == 0 && cell.cellFile().source.rfind("built-in:", 0) != 0;
    return fromFile ? QString::fromStdString(uri.substr(5)) : QString();
}

StereoTabBinding::StereoTabBinding(ui::MainWindow& window, CellSession& cell)
    : window_(window), cell_(cell) {
    ui::StereoTab* tab = window_.stereoTab();
    StereoMatching* matching = cell_.camera()->stereoMatching();
    ui::StereoTab::ViewSource views;
    if (matching) {
        // The camera outlives the binding (the controller drops the binding first).
        views = [camera = cell_.camera()] {
            StereoMatching* m = camera->stereoMatching();
            return m ? m->newestStereoView() : nullptr;
        };
    }
    tab->setMatcher(matching ? std::optional(matching->matcherSettings()) : std::nullopt,
                    std::move(views), cellFilePathOf(cell_));
    connect(tab, &ui::StereoTab::settingsEdited, this, &StereoTabBinding::apply);
    connect(tab, &ui::StereoTab::saveRequested, this, &StereoTabBinding::save);
}

StereoTabBinding::~StereoTabBinding() {
    disconnect(window_.stereoTab(), nullptr, this, nullptr);
    // The tab lets go of the camera's views before the cell closes.
    window_.stereoTab()->setMatcher(std::nullopt, {}, {});
}

void StereoTabBinding::apply(const stereo::StereoMatcherSettings& settings) {
    StereoMatching* matching = cell_.camera()->stereoMatching();
    if (!matching) return;
    if (Status s = matching->setMatcherSettings(settings); !s)
        window_.stereoTab()->showMatcherMessage(QString::fromStdString(s.message()));
}

void StereoTabBinding::save(const QString& path, const stereo::StereoMatcherSettings& settings) {
    if (path.isEmpty()) {
        // No cell file yet: Cell → Save asks where and writes the whole cell, whose
        // stereo_matcher is the running matcher's (CellSession::currentCell).
        apply(settings);
        window_.cellMenu()->saveAction()->trigger();
        window_.stereoTab()->showMatcherMessage(
            tr("This cell was read from no cell file: Cell → Save writes it whole, with these "
               "parameters."));
        return;
    }
    if (saving_ && saving_->isRunning()) return;  // the tab hears of the one running
    saving_ = std::make_unique<QFutureWatcher<QString>>();
    savingPath_ = path;
    connect(saving_.get(), &QFutureWatcher<QString>::finished, this,
            [this] { window_.stereoTab()->saveFinished(savingPath_, saving_->result()); });
    saving_->setFuture(QtConcurrent::run([file = path.toStdString(), settings] {
        const Status s = saveStereoMatcherIntoCellFile(file, settings);
        return s ? QString() : QString::fromStdString(s.message());
    }));
}

}  // namespace vgr::app
