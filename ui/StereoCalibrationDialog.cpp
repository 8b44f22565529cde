#include "ui/StereoCalibrationDialog.h"

#include "core/calibration/StereoCalibrationFile.h"
#include "ui/CalibrationBoardEditor.h"
#include "ui/CoverageBars.h"
#include "ui/ImageOverlay.h"
#include "ui/LiveBoardView.h"
#include "ui/SampleThumbnails.h"

#include <QCheckBox>
#include <QDir>
#include <QFileDialog>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent>

namespace vgr::ui {

namespace {

constexpr int kPreviewWidth = 400;

calib::SampleCoverage::Settings coverageSettings() {
    calib::SampleCoverage::Settings s;
    s.enoughSamples = StereoCalibrationDialog::kEnoughSamples;
    return s;
}

}  // namespace

StereoCalibrationDialog::StereoCalibrationDialog(OperatorSession& session, QWidget* parent)
    : QDialog(parent),
      session_(session),
      samples_(coverageSettings()),
      progress_(std::make_shared<std::atomic<double>>(0.0)) {
    setObjectName("StereoCalibrationDialog");
    setWindowTitle(tr("Stereo calibration"));
    auto* layout = new QVBoxLayout(this);

    boardEditor_ = new CalibrationBoardEditor(this);
    layout->addWidget(boardEditor_);

    auto* views = new QHBoxLayout;
    leftView_ = new LiveBoardView(this);
    rightView_ = new LiveBoardView(this);
    leftView_->setObjectName("StereoLeftView");
    rightView_->setObjectName("StereoRightView");
    rightView_->clear();
    for (LiveBoardView* v : {leftView_, rightView_}) {
        v->setMinimumSize(kPreviewWidth, kPreviewWidth * 3 / 4);
        views->addWidget(v, 1);
    }
    auto* coverageBox = new QGroupBox(tr("Coverage"), this);
    auto* coverageLayout = new QVBoxLayout(coverageBox);
    coverage_ = new CoverageBars(coverageBox);
    coverageLayout->addWidget(coverage_);
    coverageLayout->addStretch(1);
    views->addWidget(coverageBox);
    layout->addLayout(views);

    status_ = new QLabel(this);
    status_->setObjectName("CalibrationStatus");
    status_->setWordWrap(true);
    layout->addWidget(status_);

    thumbnails_ = new SampleThumbnails(this);
    thumbnails_->setMinimumHeight(130);
    layout->addWidget(thumbnails_, 1);

    auto* buttons = new QHBoxLayout;
    remove_ = new QPushButton(tr("Remove sample"), this);
    remove_->setToolTip(tr("Remove the selected sample (Delete)"));
    load_ = new QPushButton(tr("Load samples…"), this);
    load_->setToolTip(
        tr("Calibrate again from a folder of image pairs (left-NNNN.png, "
           "right-NNNN.png), e.g. one saved here"));
    fixIntrinsics_ = new QCheckBox(tr("Keep intrinsics of an earlier calibration"), this);
    fixIntrinsics_->setToolTip(
        tr("Keep K1, D1, K2, D2 of a calibration file; solve the right "
           "camera's pose (R, T) only"));
    calibrate_ = new QPushButton(tr("Calibrate"), this);
    calibrate_->setObjectName("CalibrateButton");
    save_ = new QPushButton(tr("Save…"), this);
    save_->setToolTip(tr("Write stereo.yaml and the samples' images into a folder"));
    auto* close = new QPushButton(tr("Close"), this);
    for (QWidget* w : std::initializer_list<QWidget*>{remove_, load_, fixIntrinsics_})
        buttons->addWidget(w);
    buttons->addStretch(1);
    for (QWidget* w : std::initializer_list<QWidget*>{calibrate_, save_, close})
        buttons->addWidget(w);
    layout->addLayout(buttons);

    progressBar_ = new QProgressBar(this);
    progressBar_->setRange(0, 100);
    progressBar_->hide();
    layout->addWidget(progressBar_);
    result_ = new QLabel(this);
    result_->setObjectName("CalibrationResult");
    result_->setWordWrap(true);
    result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    live_ = new QLabel(this);
    live_->setObjectName("CalibrationLive");
    layout->addWidget(result_);
    layout->addWidget(live_);

    connect(boardEditor_, &CalibrationBoardEditor::boardChanged, this,
            &StereoCalibrationDialog::onBoardChanged);
    connect(thumbnails_, &SampleThumbnails::removeRequested, this,
            &StereoCalibrationDialog::removeSample);
    connect(remove_, &QPushButton::clicked, this, [this] {
        if (thumbnails_->currentRow() >= 0) removeSample(thumbnails_->currentRow());
    });
    connect(calibrate_, &QPushButton::clicked, this, &StereoCalibrationDialog::startCalibration);
    connect(save_, &QPushButton::clicked, this, &StereoCalibrationDialog::chooseSaveFolder);
    connect(load_, &QPushButton::clicked, this, &StereoCalibrationDialog::chooseLoadFolder);
    connect(fixIntrinsics_, &QCheckBox::toggled, this,
            &StereoCalibrationDialog::chooseFixedIntrinsics);
    connect(close, &QPushButton::clicked, this, &QDialog::close);
    connect(&examineRun_, &QFutureWatcher<calib::PairDetection>::finished, this,
            &StereoCalibrationDialog::onExamined);
    connect(&calibrationRun_, &QFutureWatcher<CalibrationOutcome>::finished, this,
            &StereoCalibrationDialog::onCalibrated);
    connect(&loadRun_, &QFutureWatcher<std::shared_ptr<Loaded>>::finished, this,
            &StereoCalibrationDialog::onLoaded);
    connect(&timer_, &QTimer::timeout, this, &StereoCalibrationDialog::refresh);
    timer_.start(kRefreshIntervalMs);

    setBoard(calib::CalibrationBoard{});
    showSampleState();
    setStatus(
        tr("Hold the board in view of both cameras, then move it: across the image, near "
           "and far, tilted"));
    resize(1280, 900);
}

// The workers hold copies of what they use; one still running finishes into the void.
StereoCalibrationDialog::~StereoCalibrationDialog() = default;

void StereoCalibrationDialog::setBoard(const calib::CalibrationBoard& board) {
    boardEditor_->setBoard(board);
}

calib::CalibrationBoard StereoCalibrationDialog::board() const { return boardEditor_->board(); }

void StereoCalibrationDialog::onBoardChanged() {
    // Samples of another board cannot be calibrated together.
    samples_.clear();
    thumbnails_->clear();
    calibration_.reset();
    last_.reset();
    showSampleState();
    showCalibration();
}

void StereoCalibrationDialog::refresh() {
    if (calibrating_) progressBar_->setValue(static_cast<int>(100.0 * progress_->load()));
    const auto snapshot = session_.snapshot();
    if (!snapshot || !snapshot->frame || examineRun_.isRunning() || loading_) return;
    if (snapshot->frame->sequence == lastFrameSequence_) return;
    lastFrameSequence_ = snapshot->frame->sequence;
    examine(snapshot->frame);
}

void StereoCalibrationDialog::examine(std::shared_ptr<const Frame> frame) {
    if (frame->right.empty()) {
        setStatus(tr("This camera delivers no right image: a stereo calibration needs both"));
        return;
    }
    const calib::CalibrationBoard board = boardEditor_->board();
    if (!calib::validate(board, "board")) return;
    examineRun_.setFuture(QtConcurrent::run([frame, board, calibration = calibration_] {
        return calib::detectStereoPair(board, frame->left, frame->right, calibration.get());
    }));
}

void StereoCalibrationDialog::onExamined() {
    calib::PairDetection d = examineRun_.result();
    ++framesExamined_;
    leftView_->showDetection(d.left, d.sample.left);
    rightView_->showDetection(d.right, d.sample.right);
    last_ = d;
    showLive(d);
    if (calibrating_) return;  // the samples are being calibrated: keep them
    if (!d.seenInBoth()) {
        setStatus(d.sample.left.found()
                      ? tr("Board seen in the left image only")
                      : (d.sample.right.found() ? tr("Board seen in the right image only")
                                                : tr("No board in view")));
        return;
    }
    const QImage thumbnail = frameImageToQImage(d.left);
    switch (samples_.offer(std::move(d))) {
        case calib::StereoSampleSet::Verdict::Kept:
            ++samplesTaken_;
            thumbnails_->addSample(thumbnail, tr("sample %1").arg(samplesTaken_));
            setStatus(tr("Sample kept (in all: %n)", nullptr, int(samples_.samples().size())));
            showSampleState();
            emit sampleKept(static_cast<int>(samples_.samples().size()));
            break;
        case calib::StereoSampleSet::Verdict::TooSimilar:
            setStatus(tr("Board seen, but too like a kept sample: move or tilt it"));
            break;
        case calib::StereoSampleSet::Verdict::NotInBothImages:
            break;
    }
}

void StereoCalibrationDialog::removeSample(int index) {
    if (index < 0 || index >= static_cast<int>(samples_.samples().size())) return;
    if (calibrating_) return;
    samples_.remove(static_cast<std::size_t>(index));
    thumbnails_->removeSample(index);
    setStatus(tr("Sample removed (left: %n)", nullptr, int(samples_.samples().size())));
    showSampleState();
}

void StereoCalibrationDialog::showSampleState() {
    coverage_->setProgress(samples_.coverage().progress());
    const bool ready = samples_.coverage().readyToCalibrate();
    const bool busy = calibrating_ || loading_;
    calibrate_->setEnabled(ready && !busy);
    calibrate_->setToolTip(
        ready ? tr("Calibrate from the samples (%n)", nullptr, int(samples_.samples().size()))
              : tr("Available when every bar is full, or from %n samples", nullptr,
                   int(kEnoughSamples)));
    save_->setEnabled(calibration_ != nullptr && !busy);
    remove_->setEnabled(!busy);
    load_->setEnabled(!busy);
}

void StereoCalibrationDialog::startCalibration() {
    if (calibrating_ || loading_ || samples_.samples().empty()) return;
    calib::StereoCalibrationOptions options;
    if (fixedIntrinsics_) {
        options.fixIntrinsics = true;
        options.K1 = fixedIntrinsics_->K1;
        options.D1 = fixedIntrinsics_->D1;
        options.K2 = fixedIntrinsics_->K2;
        options.D2 = fixedIntrinsics_->D2;
    }
    progress_->store(0.0);
    auto progress = progress_;
    options.progress = [progress](double p, const std::string&) { progress->store(p); };
    const calib::CalibrationBoard board = boardEditor_->board();
    calibrationRun_.setFuture(
        QtConcurrent::run([samples = samples_.stereoSamples(), board, options] {
            return std::make_shared<const Result<calib::StereoCalibration>>(
                calib::calibrateStereo(samples, calib::BoardDetector(board), options));
        }));
    calibrating_ = true;
    progressBar_->setValue(0);
    progressBar_->show();
    setStatus(tr("Calibrating (samples: %n)…", nullptr, int(samples_.samples().size())));
    showSampleState();
}

void StereoCalibrationDialog::onCalibrated() {
    calibrating_ = false;
    progressBar_->hide();
    const auto result = calibrationRun_.result();
    if (!*result) {
        setStatus(tr("Calibration failed: %1").arg(QString::fromStdString(result->error())));
        showSampleState();
        return;
    }
    calibration_ = std::make_shared<const calib::StereoCalibration>(result->value());
    setStatus(tr("Calibrated; hold the board in view to check it live"));
    showSampleState();
    showCalibration();
    emit calibrated();
}

void StereoCalibrationDialog::showCalibration() {
    if (!calibration_) {
        result_->setText(tr("Not calibrated yet"));
        live_->clear();
        return;
    }
    const calib::StereoCalibration& c = *calibration_;
    QString text =
        tr("RMS %1 px; epipolar RMS after rectification %2 px; left fx %3 fy %4 px, right fx "
           "%5 fy %6 px; baseline %7 mm; views used: %8")
            .arg(c.rms, 0, 'f', 3)
            .arg(c.epipolarRmsPx, 0, 'f', 3)
            .arg(c.K1.at<double>(0, 0), 0, 'f', 1)
            .arg(c.K1.at<double>(1, 1), 0, 'f', 1)
            .arg(c.K2.at<double>(0, 0), 0, 'f', 1)
            .arg(c.K2.at<double>(1, 1), 0, 'f', 1)
            .arg(c.baselineMm(), 0, 'f', 2)
            .arg(c.views.size());
    if (c.intrinsicsFixed) text += tr(" (intrinsics kept)");
    for (const auto& r : c.rejected)
        text += tr("\nrejected %1: %2")
                    .arg(QString::fromStdString(r.name), QString::fromStdString(r.reason));
    result_->setText(text);
}

void StereoCalibrationDialog::showLive(const calib::PairDetection& d) {
    if (!calibration_) return;
    if (!d.epipolar) {
        live_->setText(tr("Live: the board is not in view of both cameras"));
        return;
    }
    QString text = tr("Live: epipolar error %1 px RMS, %2 px max")
                       .arg(d.epipolar->rmsPx, 0, 'f', 3)
                       .arg(d.epipolar->maxPx, 0, 'f', 3);
    if (d.squareMm)
        text += tr("; square %1 mm (board: %2 mm)")
                    .arg(*d.squareMm, 0, 'f', 2)
                    .arg(calibration_->board.squareMm, 0, 'f', 2);
    live_->setText(text);
}

Status StereoCalibrationDialog::fixIntrinsicsFrom(const QString& yamlPath) {
    auto read = calib::readStereoCalibration(yamlPath.toStdString());
    if (!read) return Status::failure(read.error());
    fixedIntrinsics_ = std::move(read).value();
    const QSignalBlocker block(fixIntrinsics_);
    fixIntrinsics_->setChecked(true);
    fixIntrinsics_->setToolTip(tr("Keeping K1, D1, K2, D2 of %1").arg(yamlPath));
    return Status::success();
}

void StereoCalibrationDialog::chooseFixedIntrinsics(bool on) {
    if (!on) {
        fixedIntrinsics_.reset();
        return;
    }
    const QString path = QFileDialog::getOpenFileName(this, tr("Keep the intrinsics of"), {},
                                                      tr("Calibration (*.yaml *.yml)"));
    Status s = path.isEmpty() ? Status::failure("no file chosen") : fixIntrinsicsFrom(path);
    if (!s) {
        const QSignalBlocker block(fixIntrinsics_);
        fixIntrinsics_->setChecked(false);
        if (!path.isEmpty())
            QMessageBox::warning(this, windowTitle(), QString::fromStdString(s.message()));
    }
}

Status StereoCalibrationDialog::saveTo(const QString& directory) {
    if (!calibration_) return Status::failure(tr("Nothing calibrated yet").toStdString());
    if (!QDir().mkpath(directory))
        return Status::failure(tr("%1: cannot create the folder").arg(directory).toStdString());
    const std::string yaml = QDir(directory).filePath("stereo.yaml").toStdString();
    if (Status s = calib::writeStereoCalibration(*calibration_, yaml); !s) return s;
    if (Status s = samples_.saveImages(directory.toStdString()); !s) return s;
    setStatus(tr("Saved %1 and the image pairs (%n)", nullptr, int(samples_.samples().size()))
                  .arg(QString::fromStdString(yaml)));
    emit saved(QString::fromStdString(yaml));
    return Status::success();
}

void StereoCalibrationDialog::chooseSaveFolder() {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Save the calibration into"));
    if (dir.isEmpty()) return;
    if (Status s = saveTo(dir); !s)
        QMessageBox::warning(this, windowTitle(), QString::fromStdString(s.message()));
}

void StereoCalibrationDialog::loadSamplesFrom(const QString& directory) {
    if (loading_ || calibrating_) return;
    loading_ = true;
    const calib::CalibrationBoard board = boardEditor_->board();
    loadRun_.setFuture(QtConcurrent::run([dir = directory.toStdString(), board] {
        auto loaded = std::make_shared<Loaded>();
        loaded->set = calib::StereoSampleSet(coverageSettings());
        loaded->outcome = loaded->set.load(dir, board);
        return loaded;
    }));
    setStatus(tr("Loading the samples of %1…").arg(directory));
    showSampleState();
}

void StereoCalibrationDialog::onLoaded() {
    loading_ = false;
    const std::shared_ptr<Loaded> loaded = loadRun_.result();
    if (!loaded->outcome) {
        setStatus(tr("Cannot load: %1").arg(QString::fromStdString(loaded->outcome.error())));
        showSampleState();
        return;
    }
    samples_ = std::move(loaded->set);
    thumbnails_->clear();
    samplesTaken_ = 0;
    for (const auto& s : samples_.samples()) {
        ++samplesTaken_;
        thumbnails_->addSample(frameImageToQImage(s.left), QString::fromStdString(s.sample.name));
    }
    QString text = tr("Loaded samples: %n", nullptr, int(samples_.samples().size()));
    for (const auto& why : loaded->outcome.value())
        text += QStringLiteral("; ") + QString::fromStdString(why);
    setStatus(text);
    showSampleState();
    // Loaded samples are calibrated as they are, whatever their coverage.
    calibrate_->setEnabled(samples_.samples().size() >= 4);
}

void StereoCalibrationDialog::chooseLoadFolder() {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Load the samples of"));
    if (!dir.isEmpty()) loadSamplesFrom(dir);
}

void StereoCalibrationDialog::setStatus(const QString& text) { status_->setText(text); }

}  // namespace vgr::ui
