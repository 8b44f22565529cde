#include "ui/MainWindow.h"

#include "core/perception/TargetObservation.h"
#include "ui/CellMenu.h"
#include "ui/CloudRenderer.h"
#include "ui/CloudScene.h"
#include "ui/CloudView.h"
#include "ui/DriverDialog.h"
#include "ui/HandEyeCalibrationDialog.h"
#include "ui/ImageView.h"
#include "ui/LanguageMenu.h"
#include "ui/LoopStatusBar.h"
#include "ui/ObservationView.h"
#include "ui/PickAnchor.h"
#include "ui/PlaybackBar.h"
#include "ui/RecordControls.h"
#include "ui/StepTestPanel.h"
#include "ui/StereoCalibrationDialog.h"
#include "ui/StereoTab.h"
#include "ui/StopKeyFilter.h"
#include "ui/TuningPanel.h"

#include <QApplication>
#include <QCloseEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <QVBoxLayout>

namespace vgr::ui {
namespace {

QPointF toQt(cv::Point2i p) { return QPointF(p.x, p.y); }

QIcon toolIcon(const char* name) {
    return QIcon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(name)));
}

}  // namespace

MainWindow::MainWindow(OperatorSession& session, QSettings& store, QStringList driverUris,
                       QWidget* parent)
    : QMainWindow(parent),
      session_(&session),
      store_(store),
      driverUris_(std::move(driverUris)),
      settings_(loadUiSettings(store)) {
    setWindowTitle(tr("VGR Operator"));
    setObjectName("MainWindow");

    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(4, 4, 4, 0);
    layout->setSpacing(4);
    modeBar_ = new ModeBar(central);
    modeBar_->setStartOnSelect(settings_.startTrackingOnSelect);
    layout->addWidget(modeBar_);
    // The image dominates (it is where the operator picks); the cloud and the tuning panel
    // share the column beside it as tabs, so neither steals the image's height.
    auto* splitter = new QSplitter(Qt::Horizontal, central);
    splitter->setObjectName("ViewSplitter");
    splitter->setChildrenCollapsible(false);
    image_ = new ImageView(splitter);
    sideTabs_ = new QTabWidget(splitter);
    sideTabs_->setObjectName("SideTabs");
    cloud_ = new CloudView(sideTabs_);
    tuning_ = new TuningPanel(settings_, sideTabs_);
    sideTabs_->addTab(cloud_, tr("Point cloud"));
    sideTabs_->addTab(tuning_, tr("Tuning"));
    sideTabs_->setTabToolTip(0, tr("The measured cloud, the target and the contour path"));
    sideTabs_->setTabToolTip(1, tr("Gains, relay auto-tune and step tests (Ctrl+T)"));
    stereo_ = new StereoTab(sideTabs_);
    sideTabs_->addTab(stereo_, tr("Stereo"));
    sideTabs_->setTabToolTip(
        2, tr("The stereo matcher: disparity, right image, timing and parameters (Ctrl+D)"));
    splitter->addWidget(image_);
    splitter->addWidget(sideTabs_);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    splitter->setSizes({900, 600});
    layout->addWidget(splitter, 1);
    playback_ = new PlaybackBar(central);
    layout->addWidget(playback_);
    setCentralWidget(central);

    // The operator's hints in a label that wraps onto a second line, left of the loop figures:
    // a status bar message would be cut where the figures begin.
    hint_ = new QLabel(statusBar());
    hint_->setObjectName("StatusHint");
    hint_->setWordWrap(true);
    hint_->setMinimumHeight(2 * hint_->fontMetrics().height() + 2);
    statusBar()->addWidget(hint_, 1);
    hintTimer_.setSingleShot(true);
    connect(&hintTimer_, &QTimer::timeout, hint_, &QLabel::clear);
    status_ = new LoopStatusBar(statusBar());
    record_ = new RecordControls(store_, this);
    connect(record_, &RecordControls::message, this, [this](const QString& m) { showHint(m); });
    connect(playback_, &PlaybackBar::damagedFrame, this, [this](const QString& m) { showHint(m); });
    buildOverlayToolBar();
    buildMenus();
    QMenu* view = menuBar()->actions().at(1)->menu();
    QAction* showCloud = view->addAction(tr("Point cloud"));
    showCloud->setShortcut(QKeySequence(QStringLiteral("Ctrl+L"), QKeySequence::PortableText));
    connect(showCloud, &QAction::triggered, this, [this] { sideTabs_->setCurrentWidget(cloud_); });
    QAction* showTuning = view->addAction(tr("Tuning panel"));
    showTuning->setShortcut(QKeySequence(QStringLiteral("Ctrl+T"), QKeySequence::PortableText));
    connect(showTuning, &QAction::triggered, this,
            [this] { sideTabs_->setCurrentWidget(tuning_); });
    QAction* showStereo = view->addAction(tr("Stereo matcher"));
    showStereo->setShortcut(QKeySequence(QStringLiteral("Ctrl+D"), QKeySequence::PortableText));
    connect(showStereo, &QAction::triggered, this,
            [this] { sideTabs_->setCurrentWidget(stereo_); });
    view->addSeparator();
    languageMenu_ = new LanguageMenu(view, store_, this);
    // Back to the cloud tab: show the newest cloud at once, not on the next frame (the stereo
    // tab, too, draws only while shown).
    connect(sideTabs_, &QTabWidget::currentChanged, this, [this] {
        if (lastSnapshot_ && cloudStale_ && cloud_->isVisible()) updateViews(*lastSnapshot_);
        if (lastSnapshot_ && stereo_->isVisible()) stereo_->showSnapshot(*lastSnapshot_);
    });

    // STOP: the button, Esc and Space (application-wide, dialogs included).
    connect(modeBar_, &ModeBar::stopClicked, this, &MainWindow::onStop);
    stopKeys_ = new StopKeyFilter([this] { onStop(); }, this);
    qApp->installEventFilter(stopKeys_);

    connect(modeBar_, &ModeBar::startClicked, this, &MainWindow::onStart);
    connect(modeBar_, &ModeBar::startOnSelectToggled, this, [this](bool atOnce) {
        settings_.startTrackingOnSelect = atOnce;
        saveSettings();
    });
    connect(modeBar_, &ModeBar::clearContourClicked, this, [this] {
        clearContour();
        showHint(tr("Click the contour start point"));
    });
    connect(modeBar_, &ModeBar::pickModeChanged, this, [this](PickMode mode) {
        if (mode == PickMode::Contour)
            showHint(contourPicks_ == 0 ? tr("Click the contour start point")
                                        : tr("Click to move the nearer point, or press Start"));
        else if (mode == PickMode::Track)
            showHint(tr("Click the target to track"));
        else {
            sideTabs_->setCurrentWidget(tuning_);
            showHint(tr("Set up the step test in the tuning panel, then press Start"));
        }
        contourDirty_ = true;
    });
    connect(modeBar_, &ModeBar::movePlateToggled, this, [this](bool on) {
        image_->setInteraction(on ? ImageView::Interaction::DragHandTarget
                                  : ImageView::Interaction::Pick);
        if (on) showHint(tr("Drag on the image to move the plate; untoggle to pick again"));
    });
    connect(image_, &ImageView::pixelClicked, this, &MainWindow::onImageClicked);
    connect(image_, &ImageView::handTargetDragged, this, [this](QPoint px) {
        if (session_ && handTargetMover_) handTargetMover_({px.x(), px.y()});
    });

    connect(tuning_, &TuningPanel::gainsChanged, this, [this](const GainProfile& p) {
        if (session_) session_->setGains(p);
    });
    connect(tuning_, &TuningPanel::stepTestRequested, this,
            [this](Axis axis, double amplitude, double duration) {
                if (session_) session_->startStepTest(axis, amplitude, duration);
                modeBar_->setPickMode(PickMode::Step);
            });
    connect(tuning_, &TuningPanel::autotuneRequested, this, [this](Axis axis) {
        if (session_) session_->startAutotune(axis);
    });

    tuning_->setGains(session.gains());
    modeBar_->setCanMovePlate(false);

    clock_.start();
    refreshTimer_.setTimerType(Qt::CoarseTimer);
    connect(&refreshTimer_, &QTimer::timeout, this, &MainWindow::refresh);
    refreshTimer_.start(kRefreshIntervalMs);

    resize(1560, 960);
    restoreGeometry(store_.value("window/geometry").toByteArray());
    restoreState(store_.value("window/state").toByteArray());
    showHint(tr("Click the target to track"));
}

MainWindow::~MainWindow() { qApp->removeEventFilter(stopKeys_); }

void MainWindow::buildOverlayToolBar() {
    auto* bar = addToolBar(tr("Overlays"));
    bar->setObjectName("OverlayToolBar");
    bar->setMovable(false);
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->setIconSize(QSize(20, 20));
    const struct {
        const char* icon;
        QString text;
        QString tip;
        QString shortcut;
        bool OverlayLayers::*flag;
    } layers[] = {
        {"band-pass", tr("Band-pass mask"),
         tr("Show the pixels inside the height band around the target"), QStringLiteral("Ctrl+1"),
         &OverlayLayers::bandPassMask},
        {"candidates", tr("Candidates"),
         tr("Show every candidate blob with its id, score and why the chosen "
            "one won"),
         QStringLiteral("Ctrl+2"), &OverlayLayers::blobs},
        {"prediction", tr("Prediction"),
         tr("Show where the target is predicted while it is not seen"), QStringLiteral("Ctrl+3"),
         &OverlayLayers::predicted},
        {"axes", tr("Axes"), tr("Show the measured major (orange) and minor (blue) axes"),
         QStringLiteral("Ctrl+4"), &OverlayLayers::axes},
    };
    const OverlayLayers initial = image_->layers();
    for (const auto& l : layers) {
        QAction* a = bar->addAction(toolIcon(l.icon), l.text);
        a->setCheckable(true);
        a->setChecked(initial.*(l.flag));
        // Shortcuts are not translated; how they are written is (Ctrl is Strg in German).
        const QKeySequence keys(l.shortcut, QKeySequence::PortableText);
        a->setShortcut(keys);
        a->setToolTip(
            QStringLiteral("%1 (%2)").arg(l.tip, keys.toString(QKeySequence::NativeText)));
        const auto flag = l.flag;
        connect(a, &QAction::toggled, this, [this, flag](bool on) {
            OverlayLayers current = image_->layers();
            current.*flag = on;
            image_->setLayers(current);
        });
    }
    bar->addSeparator();
    QAction* fit = bar->addAction(toolIcon("fit-image"), tr("Fit image"));
    fit->setShortcut(QKeySequence(QStringLiteral("Ctrl+0"), QKeySequence::PortableText));
    fit->setToolTip(tr("Show the whole image again (Ctrl+0)"));
    connect(fit, &QAction::triggered, image_, &ImageView::resetView);
    QAction* resetCloud = bar->addAction(toolIcon("reset-cloud"), tr("Reset cloud view"));
    resetCloud->setShortcut(QKeySequence(QStringLiteral("Ctrl+R"), QKeySequence::PortableText));
    resetCloud->setToolTip(
        tr("Frame the current cloud again, seen from behind the camera (Ctrl+R)"));
    connect(resetCloud, &QAction::triggered, cloud_, &CloudView::resetView);

    auto* recording = addToolBar(tr("Recording"));
    recording->setObjectName("RecordingToolBar");
    recording->setMovable(false);
    recording->addWidget(record_);
}

void MainWindow::buildMenus() {
    QMenu* cell = menuBar()->addMenu(tr("&Cell"));
    cell->setObjectName("CellMenu");
    cellMenu_ = new CellMenu(
        cell, settings_, [this] { saveSettings(); }, this);
    connect(cellMenu_, &CellMenu::message, this, [this](const QString& m) { showHint(m); });
    cell->addSeparator();
    QAction* connectTo = cell->addAction(tr("&Connect to…"));
    connectTo->setShortcut(QKeySequence(QStringLiteral("Ctrl+K"), QKeySequence::PortableText));
    connectTo->setToolTip(tr("Choose the camera and robot drivers (simulated cell or real)"));
    connect(connectTo, &QAction::triggered, this, &MainWindow::chooseDriver);
    QAction* record = cell->addAction(tr("&Record…"));
    record->setObjectName("RecordAction");
    record->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+R"), QKeySequence::PortableText));
    record->setToolTip(tr("Record the live camera into a new folder under the one you choose"));
    connect(record, &QAction::triggered, record_, &RecordControls::chooseFolderAndStart);
    cell->addSeparator();
    QAction* stereo = cell->addAction(tr("Calibrate &stereo…"));
    stereo->setObjectName("CalibrateStereoAction");
    stereo->setToolTip(tr("Guided stereo calibration over the live camera"));
    connect(stereo, &QAction::triggered, this, &MainWindow::openStereoCalibration);
    QAction* handEye = cell->addAction(tr("Calibrate &hand-eye…"));
    handEye->setObjectName("CalibrateHandEyeAction");
    handEye->setToolTip(tr("Camera-to-flange calibration: the robot visits poses about the board"));
    connect(handEye, &QAction::triggered, this, &MainWindow::openHandEyeCalibration);
    cell->addSeparator();
    QAction* quit = cell->addAction(tr("&Quit"));
    quit->setShortcut(QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &QWidget::close);
    menuBar()->addMenu(tr("&View"));
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* keys = help->addAction(tr("&Keys and mouse"));
    connect(keys, &QAction::triggered, this, [this] {
        QMessageBox::information(
            this, tr("Keys and mouse"),
            tr("Esc or Space: STOP (anywhere, always)\n"
               "Image: left click picks; wheel zooms; right or middle drag pans; right "
               "double-click or Ctrl+0 fits\n"
               "Cloud: left drag rotates; right drag or wheel zooms; middle or Shift+left drag "
               "pans; Ctrl+R or Reset view frames the current cloud again\n"
               "Ctrl+1..4: band-pass mask, candidates, prediction, axes\n"
               "Ctrl+L: point cloud; Ctrl+T: tuning panel; Ctrl+K: connect to another cell\n"
               "Ctrl+O: open a cell file; Ctrl+S: save the cell with the gains in use"));
    });
}

void MainWindow::openStereoCalibration() {
    if (!session_) return;
    if (!stereoCalibration_) {
        stereoCalibration_ = new StereoCalibrationDialog(*session_, this);
        stereoCalibration_->setAttribute(Qt::WA_DeleteOnClose);
        connect(stereoCalibration_, &QObject::destroyed, this,
                [this] { stereoCalibration_ = nullptr; });
        // The hand-eye page measures the board with the camera just calibrated.
        connect(stereoCalibration_, &StereoCalibrationDialog::saved, this,
                [this](const QString& p) {
                    if (handEyeCalibration_) (void)handEyeCalibration_->loadStereoCalibration(p);
                });
    }
    stereoCalibration_->show();
    stereoCalibration_->raise();
}

void MainWindow::openHandEyeCalibration() {
    if (!session_) return;
    if (!handEyeCalibration_) {
        handEyeCalibration_ = new HandEyeCalibrationDialog(*session_, this);
        handEyeCalibration_->setAttribute(Qt::WA_DeleteOnClose);
        connect(handEyeCalibration_, &QObject::destroyed, this,
                [this] { handEyeCalibration_ = nullptr; });
        if (stereoCalibration_ && stereoCalibration_->calibration())
            handEyeCalibration_->setStereoCalibration(
                std::make_shared<const calib::StereoCalibration>(
                    *stereoCalibration_->calibration()));
    }
    handEyeCalibration_->show();
    handEyeCalibration_->raise();
}

// The dialogs hold the session they were opened on: another cell closes them.
void MainWindow::closeCalibrationDialogs() {
    delete stereoCalibration_;
    delete handEyeCalibration_;
}

void MainWindow::setHandTargetMover(std::function<void(cv::Point2i)> mover) {
    handTargetMover_ = std::move(mover);
    modeBar_->setCanMovePlate(static_cast<bool>(handTargetMover_));
}

void MainWindow::setSession(OperatorSession* session) {
    closeCalibrationDialogs();
    session_ = session;
    selection_.cancel();
    lastSnapshot_.reset();
    shownFrame_.reset();
    shownObservation_.reset();
    selectedPixel_.reset();
    clearContour();
    cloud_->frameNextCloud();  // another cell: its cloud can be anywhere
    setHandTargetMover({});
    if (session_)
        tuning_->setGains(session_->gains());
    else
        modeBar_->setState(OperatorMode::Idle, tr("not connected"));
}

void MainWindow::setRecorder(SessionRecorder* recorder) { record_->setRecorder(recorder); }

void MainWindow::setPlayback(PlaybackTransport* transport) { playback_->setTransport(transport); }

void MainWindow::refresh() {
    record_->refresh();  // the recording's figures move even when the snapshot does not
    playback_->refresh();
    if (!session_) return;
    auto snapshot = session_->snapshot();
    if (!snapshot) return;
    if (snapshot == lastSnapshot_ && !contourDirty_) return;  // nothing new: no work
    if (!lastSnapshot_ || snapshot->robot.timestampS < lastSnapshot_->robot.timestampS)
        cameraPoses_.clear();
    lastSnapshot_ = snapshot;
    cameraPoses_.push(snapshot->robot.timestampS, snapshot->robot.toolInBase);
    updateViews(*snapshot);
}

void MainWindow::updateViews(const SessionSnapshot& s) {
    const bool newFrame = s.frame && s.frame != shownFrame_;
    if (newFrame) image_->setImage(frameImageToQImage(s.frame->left));

    ImageOverlay overlay;
    if (s.observation) addObservationToOverlay(*s.observation, s.intrinsics, overlay);
    if (s.holdPointPx) overlay.holdPoint = QPointF(s.holdPointPx->x, s.holdPointPx->y);
    if (selectedPixel_ && modeBar_->pickMode() == PickMode::Track)
        overlay.selectedPixel = QPointF(*selectedPixel_);
    std::optional<ContourPoints> contour;
    if (contourPicks_ > 0)
        contour = shownContour();
    else if (s.contour)
        contour = s.contour;
    if (contour) {
        overlay.contourStart = toQt(contour->startPx);
        if (contour->hasEnd) overlay.contourEnd = toQt(contour->endPx);
    }
    image_->setOverlay(std::move(overlay));

    // A run that holds for stale data says so where the operator looks: the robot stands or
    // crawls while the mode still reads running.
    const QString holding = holdWarning(s);
    const QString held =
        holding.isEmpty()
            ? QString()
            : tr("robot held %1 % of the time").arg(100.0 * s.holds.fraction, 0, 'f', 0);
    const QString detail = QString::fromStdString(s.statusText);
    // Locked means measured: the operator sees which axes are the track's prediction.
    const bool tracking = s.mode == OperatorMode::Tracking || s.mode == OperatorMode::StepTest;
    const QString predicted =
        tracking && s.observation ? predictedAxesNote(*s.observation) : QString();
    QStringList notes;
    if (!held.isEmpty()) notes << held;
    if (!predicted.isEmpty()) notes << predicted;
    modeBar_->setState(s.mode, detail, notes.join(QStringLiteral("; ")));
    const bool alarming = s.mode == OperatorMode::TargetLost || s.mode == OperatorMode::Fault;
    if (alarming)
        image_->setBanner(QStringLiteral("%1: %2").arg(
                              modeLabel(s.mode), held.isEmpty() ? detail : detail + "; " + held),
                          modeColor(s.mode));
    else if (!holding.isEmpty())
        image_->setBanner(holding, modeColor(OperatorMode::TargetLost));
    else
        image_->setBanner({}, modeColor(s.mode));
    status_->showSnapshot(s);
    tuning_->showSnapshot(s);
    // Colouring the disparity is a pass over the image: only while the tab is in front.
    if (stereo_->isVisible()) stereo_->showSnapshot(s);
    if (const auto answer = selection_.answer(s, clock_.elapsed())) showHint(*answer);

    // The cloud is rebuilt (a pass over every point, then a VTK render) only while its tab
    // is in front; behind the tuning tab it would take most of a core for nothing.
    const bool cloudChanged = newFrame || contourDirty_ || s.observation != shownObservation_;
    if (cloudChanged && !cloud_->isVisible()) cloudStale_ = true;
    if ((cloudChanged || cloudStale_) && cloud_->isVisible()) {
        cloudStale_ = false;
        CloudScene scene;
        scene.frame = s.frame;
        scene.intrinsics = s.intrinsics;
        if (s.observation) addObservationToCloudScene(*s.observation, s.intrinsics, scene);
        if (contour && contour->hasEnd && s.frame)
            scene.contourPathMm =
                contourPathOnCloud(s.frame->cloud, contour->startPx, contour->endPx);
        cloud_->setScene(scene);
    }
    shownFrame_ = s.frame;
    shownObservation_ = s.observation;
    contourDirty_ = false;
}

void MainWindow::onImageClicked(QPoint pixel) {
    if (!session_) return;
    switch (modeBar_->pickMode()) {
        case PickMode::Track:
            selectedPixel_ = pixel;
            session_->selectTarget({pixel.x(), pixel.y()});
            if (modeBar_->startOnSelect()) session_->startTracking();
            // Said once the tracker answered (updateViews): a pick on bare table selects nothing.
            showHint(selection_.clicked(pixel, modeBar_->startOnSelect(), lastSnapshot_.get(),
                                        clock_.elapsed()),
                     0);
            contourDirty_ = true;
            break;
        case PickMode::Contour:
            onContourClick(pixel);
            break;
        case PickMode::Step:
            showHint(tr("Step mode: clicks do nothing; use Track or Contour to pick"));
            break;
    }
}

void MainWindow::clearContour() {
    contour_ = {};
    contourStartInBase_.reset();
    contourEndInBase_.reset();
    contourPicks_ = 0;
    contourDirty_ = true;
}

Pose MainWindow::cameraAtShownFrame() const {
    if (!lastSnapshot_) return Pose::Identity();
    if (lastSnapshot_->frame)
        if (const auto pose = cameraPoses_.at(lastSnapshot_->frame->timestampS)) return *pose;
    return lastSnapshot_->robot.toolInBase;
}

std::optional<Eigen::Vector3d> MainWindow::anchorNow(cv::Point2i pixel) const {
    if (!lastSnapshot_ || !lastSnapshot_->frame) return std::nullopt;
    return anchorPickedPixel(*lastSnapshot_->frame, lastSnapshot_->intrinsics, cameraAtShownFrame(),
                             pixel);
}

std::optional<cv::Point2i> MainWindow::shownPixel(const std::optional<Eigen::Vector3d>& anchor,
                                                  cv::Point2i picked) const {
    if (!anchor || !lastSnapshot_) return picked;  // no depth there: the pixel as picked
    const auto px = projectIntoImage(*anchor, lastSnapshot_->intrinsics, cameraAtShownFrame());
    if (!px) return std::nullopt;  // behind the camera now
    return cv::Point2i(int(std::lround(px->x())), int(std::lround(px->y())));
}

ContourPoints MainWindow::shownContour() const {
    ContourPoints shown = contour_;
    if (const auto s = shownPixel(contourStartInBase_, contour_.startPx)) shown.startPx = *s;
    if (contour_.hasEnd) {
        const auto e = shownPixel(contourEndInBase_, contour_.endPx);
        if (e)
            shown.endPx = *e;
        else
            shown.hasEnd = false;
    }
    return shown;
}

void MainWindow::onContourClick(QPoint pixel) {
    const cv::Point2i p(pixel.x(), pixel.y());
    // Both points as they are in this image: the camera may have moved since the first pick
    // (a finished contour, the operator moves one point and runs again).
    contour_ = shownContour();
    if (contourPicks_ == 0) {
        contour_.startPx = p;
        contourStartInBase_ = anchorNow(p);
        contour_.hasEnd = false;
        contourPicks_ = 1;
        showHint(tr("Start set; click the end point"));
    } else if (contourPicks_ == 1) {
        contour_.endPx = p;
        contourEndInBase_ = anchorNow(p);
        contour_.hasEnd = true;
        contourPicks_ = 2;
        showHint(tr("Path set; press Start to run it, or click to move the nearer point"));
    } else {
        // Re-pick: the click moves whichever point it is nearer to.
        const bool start = cv::norm(p - contour_.startPx) <= cv::norm(p - contour_.endPx);
        (start ? contour_.startPx : contour_.endPx) = p;
        (start ? contourStartInBase_ : contourEndInBase_) = anchorNow(p);
        showHint(start ? tr("Start point moved") : tr("End point moved"));
    }
    contourDirty_ = true;
    session_->setContourPoints(contour_);
}

void MainWindow::onStart() {
    if (!session_) return;
    switch (modeBar_->pickMode()) {
        case PickMode::Track:
            if (!selectedPixel_) {
                showHint(tr("Click the target in the image first"));
                return;
            }
            session_->startTracking();
            break;
        case PickMode::Contour:
            if (contourPicks_ < 2) {
                showHint(tr("Pick the start and the end point first"));
                return;
            }
            session_->startContour();
            break;
        case PickMode::Step:
            tuning_->stepTests()->requestRun();
            break;
    }
}

void MainWindow::onStop() {
    // Straight to the session: its stop() is a non-blocking message to the control thread.
    if (session_) session_->stop();
    selection_.cancel();
    showHint(tr("STOP sent"));
    // STOP ends a recording too (after the frame in flight): the operator stopped the cell.
    if (record_->recording()) record_->stop();
}

void MainWindow::chooseDriver() {
    DriverDialog dialog(driverUris_, settings_.driverUri, this);
    if (dialog.exec() != QDialog::Accepted) return;
    const QString uri = dialog.selectedUri();
    if (uri.isEmpty()) return;
    settings_.driverUri = uri;
    saveSettings();
    emit driverChangeRequested(uri);
}

void MainWindow::showHint(const QString& text, int timeoutMs) {
    hint_->setText(text);
    hint_->setToolTip(text);
    if (timeoutMs > 0)
        hintTimer_.start(timeoutMs);
    else
        hintTimer_.stop();
}

QString MainWindow::hint() const { return hint_->text(); }

void MainWindow::saveSettings() { saveUiSettings(settings_, store_); }

void MainWindow::closeEvent(QCloseEvent* event) {
    record_->stop();  // closes session.json: the recording is complete
    store_.setValue("window/geometry", saveGeometry());
    store_.setValue("window/state", saveState());
    saveSettings();
    QMainWindow::closeEvent(event);
}

}  // namespace vgr::ui
