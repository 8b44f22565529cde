#include "ui/HandEyeCalibrationDialog.h"

#include "core/calibration/HandEyeCalibrationFile.h"
#include "core/calibration/HandEyeSampling.h"
#include "core/calibration/StereoCalibrationFile.h"
#include "ui/CalibrationBoardEditor.h"
#include "ui/HandEyeSolutionTable.h"
#include "ui/LiveBoardView.h"

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent>

#include <numbers>

namespace vgr::ui {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Planned move speeds, well inside the default limits: calibration is no race.
constexpr double kMoveSpeedMmS = 150.0;
constexpr double kMoveAngularSpeedDegS = 20.0;
// A robot slower than this stands still for a manual sample.
constexpr double kAtRestMmS = 0.5;
constexpr double kAtRestRadS = 0.002;
constexpr int kLiveViewWidth = 560;

}  // namespace

HandEyeCalibrationDialog::HandEyeCalibrationDialog(OperatorSession& session, QWidget* parent)
    : QDialog(parent), session_(session) {
    setObjectName("HandEyeCalibrationDialog");
    setWindowTitle(tr("Hand-eye calibration"));
    auto* layout = new QVBoxLayout(this);
    boardEditor_ = new CalibrationBoardEditor(this);
    layout->addWidget(boardEditor_);
    // The live left image with the board found on it, beside the camera and the pose plan: the
    // operator sees what the page will sample before moving anything.
    // The row is a widget of its own with the view's height as its minimum: the word-wrapped
    // labels beside the view make the dialog's layout size the row by height-for-width, which
    // left alone ignores the view's minimum and lets the rows below overlap it.
    auto* topRow = new QWidget(this);
    topRow->setMinimumHeight(kLiveViewWidth * 3 / 4);
    auto* top = new QHBoxLayout(topRow);
    top->setContentsMargins(0, 0, 0, 0);
    live_ = new LiveBoardView(topRow);
    live_->setObjectName("HandEyeLiveView");
    live_->setMinimumSize(kLiveViewWidth, kLiveViewWidth * 3 / 4);
    top->addWidget(live_, 3);
    auto* side = new QVBoxLayout;
    top->addLayout(side, 2);
    layout->addWidget(topRow, 1);
    auto* cameraRow = new QHBoxLayout;
    camera_ = new QLabel(this);
    camera_->setWordWrap(true);
    auto* loadStereo = new QPushButton(tr("Stereo calibration…"), this);
    loadStereo->setToolTip(tr("Measure the board with the left camera of this calibration"));
    cameraRow->addWidget(camera_, 1);
    cameraRow->addWidget(loadStereo);
    side->addLayout(cameraRow);
    liveState_ = new QLabel(this);
    liveState_->setObjectName("HandEyeLiveState");
    liveState_->setWordWrap(true);
    side->addWidget(liveState_);

    auto* motionBox = new QGroupBox(tr("Poses"), this);
    auto* motion = new QVBoxLayout(motionBox);
    auto* planRow = new QHBoxLayout;
    propose_ = new QPushButton(tr("Propose poses"), this);
    propose_->setToolTip(
        tr("Tilts about the board the camera sees now, checked against the "
           "workspace and speed limits"));
    run_ = new QPushButton(tr("Run poses"), this);
    run_->setToolTip(tr("Visit the poses and take a sample at each (STOP, Esc or Space stops)"));
    auto* stop = new QPushButton(tr("STOP"), this);
    stop->setObjectName("HandEyeStop");
    stop->setStyleSheet(QStringLiteral("background: #c62828; color: white; font-weight: bold;"));
    for (QPushButton* b : {propose_, run_, stop}) planRow->addWidget(b);
    planRow->addStretch(1);
    motion->addLayout(planRow);
    poses_ = new QListWidget(this);
    motion->addWidget(poses_, 1);
    side->addWidget(motionBox, 1);
    auto* jogRow = new QHBoxLayout;
    jogRow->addWidget(new QLabel(tr("Jog by"), this));
    jogMm_ = new QDoubleSpinBox(this);
    jogMm_->setRange(0.5, 100.0);
    jogMm_->setValue(10.0);
    jogMm_->setSuffix(tr(" mm"));
    jogDeg_ = new QDoubleSpinBox(this);
    jogDeg_->setRange(0.5, 30.0);
    jogDeg_->setValue(5.0);
    jogDeg_->setSuffix(tr(" °"));
    jogRow->addWidget(jogMm_);
    jogRow->addWidget(jogDeg_);
    const char* axes[6] = {"x", "y", "z", "rx", "ry", "rz"};
    for (int axis = 0; axis < 6; ++axis)
        for (double sign : {-1.0, 1.0}) {
            auto* b = new QPushButton(
                QStringLiteral("%1%2").arg(axes[axis]).arg(sign < 0 ? "−" : "+"), this);
            b->setToolTip(tr("Move the tool along or about its own axis"));
            b->setMaximumWidth(44);
            connect(b, &QPushButton::clicked, this, [this, axis, sign] { jog(axis, sign); });
            jogRow->addWidget(b);
        }
    take_ = new QPushButton(tr("Take sample"), this);
    take_->setToolTip(tr("Take the board as seen now, at the robot's pose (it must stand still)"));
    jogRow->addWidget(take_);
    jogRow->addStretch(1);
    layout->addLayout(jogRow);

    status_ = new QLabel(this);
    status_->setObjectName("HandEyeStatus");
    status_->setWordWrap(true);
    samplesLabel_ = new QLabel(this);
    layout->addWidget(status_);
    layout->addWidget(samplesLabel_);

    auto* solveRow = new QHBoxLayout;
    solve_ = new QPushButton(tr("Solve"), this);
    solve_->setObjectName("HandEyeSolve");
    save_ = new QPushButton(tr("Save mount…"), this);
    save_->setToolTip(tr("Write the chosen mount as the YAML --camera-mount reads"));
    auto* close = new QPushButton(tr("Close"), this);
    solveRow->addWidget(solve_);
    solveRow->addStretch(1);
    solveRow->addWidget(save_);
    solveRow->addWidget(close);
    layout->addLayout(solveRow);
    table_ = new HandEyeSolutionTable(this);
    table_->setMinimumHeight(190);
    layout->addWidget(table_);
    chosen_ = new QLabel(this);
    chosen_->setWordWrap(true);
    chosen_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(chosen_);

    connect(loadStereo, &QPushButton::clicked, this, &HandEyeCalibrationDialog::chooseStereoFile);
    connect(propose_, &QPushButton::clicked, this, &HandEyeCalibrationDialog::proposePoses);
    connect(run_, &QPushButton::clicked, this, &HandEyeCalibrationDialog::runPoses);
    connect(stop, &QPushButton::clicked, this, [this] {
        session_.stop();
        awaitingPlan_ = false;
        ourPlanId_ = 0;
        setStatus(tr("STOP sent"));
    });
    connect(take_, &QPushButton::clicked, this, &HandEyeCalibrationDialog::takeSample);
    connect(solve_, &QPushButton::clicked, this, &HandEyeCalibrationDialog::solve);
    connect(save_, &QPushButton::clicked, this, &HandEyeCalibrationDialog::chooseSaveFile);
    connect(close, &QPushButton::clicked, this, &QDialog::close);
    connect(table_, &HandEyeSolutionTable::methodChosen, this, [this](calib::HandEyeMethod m) {
        if (result_ && result_->choose(m)) showChosen();
    });
    connect(live_, &LiveBoardView::shown, this, &HandEyeCalibrationDialog::showLiveState);
    connect(boardEditor_, &CalibrationBoardEditor::boardChanged, this, [this] {
        live_->setBoard(boardEditor_->board());
        views_.clear();
        result_.reset();
        table_->clearResult();
        showChosen();
    });
    connect(&detectRun_, &QFutureWatcher<std::shared_ptr<Detection>>::finished, this,
            &HandEyeCalibrationDialog::onDetected);
    connect(&solveRun_, &QFutureWatcher<std::shared_ptr<SolveOutcome>>::finished, this,
            &HandEyeCalibrationDialog::onSolved);
    connect(&timer_, &QTimer::timeout, this, &HandEyeCalibrationDialog::refresh);
    timer_.start(kRefreshIntervalMs);
    setStereoCalibration(nullptr);
    showPlan();
    showChosen();
    setStatus(tr("Bring the board into view, then Propose poses"));
    live_->setBoard(boardEditor_->board());
    resize(1180, 900);
}

HandEyeCalibrationDialog::~HandEyeCalibrationDialog() = default;

void HandEyeCalibrationDialog::setBoard(const calib::CalibrationBoard& board) {
    boardEditor_->setBoard(board);
    live_->setBoard(boardEditor_->board());
}

void HandEyeCalibrationDialog::setStereoCalibration(
    std::shared_ptr<const calib::StereoCalibration> calibration) {
    stereo_ = std::move(calibration);
    camera_->setText(stereo_ ? tr("Camera: the left camera of the stereo calibration (RMS %1 px)")
                                   .arg(stereo_->rms, 0, 'f', 3)
                             : tr("Camera: calibrated from the samples when solving (or load a "
                                  "stereo calibration)"));
}

Status HandEyeCalibrationDialog::loadStereoCalibration(const QString& yamlPath) {
    auto read = calib::readStereoCalibration(yamlPath.toStdString());
    if (!read) return Status::failure(read.error());
    setStereoCalibration(std::make_shared<const calib::StereoCalibration>(std::move(read).value()));
    return Status::success();
}

void HandEyeCalibrationDialog::chooseStereoFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Stereo calibration"), {},
                                                      tr("Calibration (*.yaml *.yml)"));
    if (path.isEmpty()) return;
    if (Status s = loadStereoCalibration(path); !s)
        QMessageBox::warning(this, windowTitle(), QString::fromStdString(s.message()));
}

bool HandEyeCalibrationDialog::runningPoses() const {
    const auto s = session_.snapshot();
    return awaitingPlan_ || (s && ourPlanId_ != 0 && s->calibration.planId == ourPlanId_ &&
                             s->mode == OperatorMode::Calibrating);
}

void HandEyeCalibrationDialog::refresh() {
    const auto s = session_.snapshot();
    if (!s) return;
    // A closed page (hidden, its timer still running for the plan) looks for no board.
    if (s->frame && isVisible()) {
        // The axes are placed with the camera the samples will be measured with.
        if (stereo_)
            live_->setCamera(stereo_->K1, stereo_->D1);
        else
            live_->setCamera(calib::pinholeCameraMatrix(s->intrinsics.fx, s->intrinsics.fy,
                                                        s->intrinsics.cx, s->intrinsics.cy),
                             cv::Mat());
        live_->offer(s->frame);
    }
    const CalibrationMotion& m = s->calibration;
    if (awaitingPlan_ && m.planId > planIdBefore_) {
        awaitingPlan_ = false;
        ourPlanId_ = m.planId;
    }
    const bool ours = ourPlanId_ != 0 && m.planId == ourPlanId_;
    if (ours && plan_) {
        if (s->mode == OperatorMode::Calibrating)
            setStatus(tr("Pose %1 of %2: %3")
                          .arg(m.poseIndex + 1)
                          .arg(plan_->poses.size())
                          .arg(QString::fromLatin1(toString(m.phase))));
        else if (m.phase == calib::HandEyeSequence::Phase::Done) {
            setStatus(tr("Poses done, samples: %n; Solve", nullptr, int(views_.size())));
            ourPlanId_ = 0;
        } else {
            setStatus(tr("Poses stopped at pose %1: %2")
                          .arg(m.poseIndex + 1)
                          .arg(QString::fromStdString(s->statusText)));
            ourPlanId_ = 0;
        }
        if (m.readyForSample() && sampleSentFor_ != m.samplesTaken && !detecting_ && s->frame &&
            s->frame->timestampS >= m.readySinceS) {
            sampleSentFor_ = m.samplesTaken;
            detect(s->frame, s->robot.toolInBase, DetectPurpose::PlanSample);
        }
    }
    if (ours && s->mode == OperatorMode::Calibrating &&
        poses_->currentRow() != static_cast<int>(m.poseIndex))
        poses_->setCurrentRow(static_cast<int>(m.poseIndex));
    updateButtons();
}

void HandEyeCalibrationDialog::updateButtons() {
    run_->setEnabled(plan_ && plan_->acceptedCount() > 0 && !runningPoses());
    solve_->setEnabled(!busy() && views_.size() >= 5);
    solve_->setToolTip(views_.size() >= 5 ? tr("Solve with all five methods")
                                          : tr("Needs at least 5 samples"));
    save_->setEnabled(result_.has_value() && !solving_);
}

void HandEyeCalibrationDialog::detect(const std::shared_ptr<const Frame>& frame, const Pose& flange,
                                      DetectPurpose purpose) {
    purpose_ = purpose;
    detecting_ = true;
    const calib::CalibrationBoard board = boardEditor_->board();
    const Intrinsics in = session_.snapshot()->intrinsics;
    detectRun_.setFuture(QtConcurrent::run([frame, flange, board, in, stereo = stereo_] {
        auto d = std::make_shared<Detection>();
        const calib::BoardDetector detector(board);
        d->view.flangeInBase = flange;
        d->view.stereo.leftSize = frame->left.size();
        d->view.stereo.rightSize = frame->right.size();
        d->view.stereo.left = detector.detect(frame->left);
        if (!frame->right.empty()) d->view.stereo.right = detector.detect(frame->right);
        const cv::Mat K =
            stereo ? stereo->K1 : calib::pinholeCameraMatrix(in.fx, in.fy, in.cx, in.cy);
        const cv::Mat D = stereo ? stereo->D1 : cv::Mat();
        auto centre = calib::boardCentreInCamera(board, d->view.stereo.left, K, D);
        if (centre)
            d->boardCentre = centre.value();
        else
            d->problem = centre.error();
        return d;
    }));
}

void HandEyeCalibrationDialog::onDetected() {
    detecting_ = false;
    const std::shared_ptr<Detection> d = detectRun_.result();
    switch (purpose_) {
        case DetectPurpose::Propose: {
            if (!d->boardCentre) {
                setStatus(tr("Cannot propose poses: %1").arg(QString::fromStdString(d->problem)));
                return;
            }
            calib::HandEyePoseSettings settings;
            settings.pivotInFlange = *d->boardCentre;
            settings.moveSpeedMmS = kMoveSpeedMmS;
            settings.moveAngularSpeedDegS = kMoveAngularSpeedDegS;
            auto plan =
                calib::planHandEyePoses(d->view.flangeInBase, settings, session_.safetyLimits());
            if (!plan) {
                setStatus(tr("Cannot propose poses: %1").arg(QString::fromStdString(plan.error())));
                return;
            }
            plan_ = std::make_shared<const calib::HandEyePosePlan>(std::move(plan).value());
            showPlan();
            setStatus(tr("Poses proposed: %n, about the board %1 mm away; Run poses", nullptr,
                         int(plan_->acceptedCount()))
                          .arg(d->boardCentre->norm(), 0, 'f', 0));
            updateButtons();
            emit posesProposed();
            return;
        }
        case DetectPurpose::PlanSample:
        case DetectPurpose::ManualSample: {
            const bool planned = purpose_ == DetectPurpose::PlanSample;
            if (d->boardCentre) {
                d->view.stereo.name = "sample " + std::to_string(views_.size() + 1);
                views_.push_back(d->view);
            } else {
                setStatus(tr("No sample here: %1").arg(QString::fromStdString(d->problem)));
            }
            // The sequence goes on to the next pose whether or not the board was seen.
            if (planned) session_.calibrationSampleTaken();
            samplesLabel_->setText(tr("Samples: %n", nullptr, int(views_.size())));
            updateButtons();
            return;
        }
    }
}

void HandEyeCalibrationDialog::proposePoses() {
    const auto s = session_.snapshot();
    if (!s || !s->frame || detecting_) return;
    detect(s->frame, s->robot.toolInBase, DetectPurpose::Propose);
}

void HandEyeCalibrationDialog::runPoses() {
    if (!plan_ || runningPoses()) return;
    const auto s = session_.snapshot();
    planIdBefore_ = s ? s->calibration.planId : 0;
    awaitingPlan_ = true;
    ourPlanId_ = 0;
    sampleSentFor_.reset();
    session_.startCalibrationMoves(plan_);
    setStatus(tr("Moving to the first pose"));
}

void HandEyeCalibrationDialog::jog(int axis, double sign) {
    const auto s = session_.snapshot();
    if (!s) return;
    const Pose from = s->robot.toolInBase;
    Pose to = from;
    double durationS = 0.0;
    if (axis < 3) {
        Eigen::Vector3d step = Eigen::Vector3d::Zero();
        step[axis] = sign * jogMm_->value();
        to.translation() += from.linear() * step;
        durationS = jogMm_->value() / kMoveSpeedMmS;
    } else {
        to.linear() = from.linear() * Eigen::AngleAxisd(sign * jogDeg_->value() * kDeg,
                                                        Eigen::Vector3d::Unit(axis - 3))
                                          .toRotationMatrix();
        durationS = jogDeg_->value() / kMoveAngularSpeedDegS;
    }
    auto plan = std::make_shared<calib::HandEyePosePlan>();
    calib::PlannedPose pose;
    pose.flangeInBase = to;
    pose.label = "jog";
    pose.moveDurationS = durationS;
    plan->poses.push_back(pose);
    awaitingPlan_ = false;
    ourPlanId_ = 0;  // a jog is not the plan: no sample is taken by itself
    session_.startCalibrationMoves(std::move(plan));
}

void HandEyeCalibrationDialog::takeSample() {
    const auto s = session_.snapshot();
    if (!s || !s->frame || detecting_) return;
    const bool atRest = s->robot.toolVelocity.head<3>().norm() < kAtRestMmS &&
                        s->robot.toolVelocity.tail<3>().norm() < kAtRestRadS;
    if (!atRest || s->frame->timestampS < s->robot.timestampS - 0.5) {
        setStatus(tr("The robot is moving: take the sample when it stands still"));
        return;
    }
    detect(s->frame, s->robot.toolInBase, DetectPurpose::ManualSample);
}

void HandEyeCalibrationDialog::solve() {
    if (busy() || views_.size() < 5) return;
    const calib::CalibrationBoard board = boardEditor_->board();
    solving_ = true;
    solveRun_.setFuture(QtConcurrent::run([views = views_, board, stereo = stereo_] {
        auto out = std::make_shared<SolveOutcome>();
        cv::Mat K, D;
        if (stereo) {
            K = stereo->K1;
            D = stereo->D1;
        } else {
            std::vector<calib::StereoSample> pairs;
            for (const auto& v : views) pairs.push_back(v.stereo);
            auto calibrated = calib::calibrateStereo(pairs, calib::BoardDetector(board));
            if (!calibrated) {
                out->error = tr("Stereo calibration from the samples: %1")
                                 .arg(QString::fromStdString(calibrated.error()))
                                 .toStdString();
                return out;
            }
            out->stereo = calibrated.value();
            K = out->stereo->K1;
            D = out->stereo->D1;
        }
        std::vector<calib::HandEyeSample> samples;
        for (const auto& v : views)
            if (auto s = calib::makeHandEyeSample(board, v.stereo.left, v.flangeInBase, K, D))
                samples.push_back(s.value());
        auto result = calib::calibrateHandEye(samples, board, K, D);
        if (!result) {
            out->error = result.error();
            return out;
        }
        out->result = result.value();
        out->samples = samples.size();
        return out;
    }));
    setStatus(tr("Solving (samples: %n)…", nullptr, int(views_.size())));
    updateButtons();
}

void HandEyeCalibrationDialog::onSolved() {
    solving_ = false;
    const std::shared_ptr<SolveOutcome> out = solveRun_.result();
    if (!out->error.empty()) {
        setStatus(tr("Cannot solve: %1").arg(QString::fromStdString(out->error)));
        return;
    }
    if (out->stereo) {
        setStereoCalibration(std::make_shared<const calib::StereoCalibration>(*out->stereo));
        camera_->setText(camera_->text() + tr(" (calibrated from these samples)"));
    }
    result_ = out->result;
    resultSamples_ = out->samples;
    table_->setResult(*result_);
    showChosen();
    updateButtons();
    setStatus(tr("Solved (samples: %n)", nullptr, int(resultSamples_)));
    emit solved();
}

void HandEyeCalibrationDialog::showChosen() {
    if (!result_) {
        chosen_->setText(tr("Not solved yet"));
        return;
    }
    const calib::HandEyeSolution& s = result_->chosen();
    const Pose& m = s.cameraInFlange;
    const Eigen::Vector3d rpy = rpyFromRotation(m.linear()) / kDeg;
    chosen_->setText(tr("Chosen: %1. Camera in flange: %2, %3, %4 mm; roll %5°, pitch %6°, "
                        "yaw %7°")
                         .arg(QString::fromLatin1(toString(s.method)))
                         .arg(m.translation().x(), 0, 'f', 2)
                         .arg(m.translation().y(), 0, 'f', 2)
                         .arg(m.translation().z(), 0, 'f', 2)
                         .arg(rpy.x(), 0, 'f', 3)
                         .arg(rpy.y(), 0, 'f', 3)
                         .arg(rpy.z(), 0, 'f', 3));
}

void HandEyeCalibrationDialog::showPlan() {
    poses_->clear();
    if (!plan_) return;
    for (const auto& p : plan_->poses) {
        auto* item =
            new QListWidgetItem(p.accepted() ? QString::fromStdString(p.label)
                                             : tr("%1: refused, %2")
                                                   .arg(QString::fromStdString(p.label),
                                                        QString::fromStdString(p.refusal)));
        if (!p.accepted()) item->setForeground(Qt::gray);
        poses_->addItem(item);
    }
}

Status HandEyeCalibrationDialog::saveTo(const QString& yamlPath) {
    if (!result_) return Status::failure(tr("Nothing solved yet").toStdString());
    Status s = calib::writeHandEyeCalibration(*result_, resultSamples_, yamlPath.toStdString());
    if (s) setStatus(tr("Saved %1").arg(yamlPath));
    return s;
}

void HandEyeCalibrationDialog::chooseSaveFile() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the camera mount"),
                                                      QStringLiteral("camera-mount.yaml"),
                                                      tr("Calibration (*.yaml *.yml)"));
    if (path.isEmpty()) return;
    if (Status s = saveTo(path); !s)
        QMessageBox::warning(this, windowTitle(), QString::fromStdString(s.message()));
}

void HandEyeCalibrationDialog::showLiveState() {
    const calib::BoardDetection& d = live_->detection();
    if (!d.found()) {
        liveState_->setText(
            tr("Live: no board in view (%1)").arg(QString::fromStdString(d.problem)));
        return;
    }
    liveState_->setText(live_->axes()
                            ? tr("Live: board found, %1 corners; its axes: x red, y green, z blue")
                                  .arg(d.corners.size())
                            : tr("Live: board found, %1 corners").arg(d.corners.size()));
}

void HandEyeCalibrationDialog::setStatus(const QString& text) { status_->setText(text); }

}  // namespace vgr::ui
