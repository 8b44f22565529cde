#include "ui/TuningPanel.h"

#include "ui/AutotunePanel.h"
#include "ui/GainTable.h"
#include "ui/StepChart.h"
#include "ui/StepTestPanel.h"
#include "ui/UiSettings.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QResizeEvent>
#include <QVBoxLayout>

namespace vgr::ui {

TuningPanel::TuningPanel(UiSettings& settings, QWidget* parent)
    : QWidget(parent), settings_(settings) {
    // Stacked until the first resize says there is room: side by side, its minimum width would
    // squeeze the image column beside it.
    columns_ = new QBoxLayout(QBoxLayout::TopToBottom, this);
    auto* layout = columns_;
    layout->setContentsMargins(6, 6, 6, 6);

    auto* gainsBox = new QGroupBox(tr("Gains of the six loops"), this);
    auto* gainsLayout = new QVBoxLayout(gainsBox);
    auto* profileRow = new QHBoxLayout;
    profiles_ = new QComboBox(gainsBox);
    profiles_->addItems({QStringLiteral("default"), QStringLiteral("paper")});
    profiles_->setToolTip(
        tr("Built-in profiles; \"paper\" holds the gains of the reference "
           "paper (Kp 0.2, Ki 0.001, Kd 0.11)"));
    auto* useBuiltin = new QPushButton(tr("Use"), gainsBox);
    useBuiltin->setToolTip(tr("Load the chosen built-in profile into the running loops"));
    auto* load = new QPushButton(tr("Load…"), gainsBox);
    load->setToolTip(tr("Load a gain profile from a JSON file"));
    auto* save = new QPushButton(tr("Save as…"), gainsBox);
    save->setToolTip(tr("Save the gains in the table as a JSON profile (written atomically)"));
    profileRow->addWidget(profiles_, 1);
    profileRow->addWidget(useBuiltin);
    profileRow->addWidget(load);
    profileRow->addWidget(save);
    gainsLayout->addLayout(profileRow);
    profileName_ = new QLabel(gainsBox);
    profileName_->setToolTip(tr("The profile the table shows, and whether it was edited"));
    gainsLayout->addWidget(profileName_);
    table_ = new GainTable(gainsBox);
    gainsLayout->addWidget(table_, 1);
    auto* autotuneBox = new QGroupBox(tr("Relay auto-tune"), gainsBox);
    auto* autotuneLayout = new QVBoxLayout(autotuneBox);
    autotune_ = new AutotunePanel(autotuneBox);
    autotuneLayout->addWidget(autotune_);
    gainsLayout->addWidget(autotuneBox);
    message_ = new QLabel(gainsBox);
    message_->setWordWrap(true);
    gainsLayout->addWidget(message_);
    layout->addWidget(gainsBox, 2);

    auto* stepBox = new QGroupBox(tr("Step test"), this);
    auto* stepLayout = new QVBoxLayout(stepBox);
    steps_ = new StepTestPanel(settings_, stepBox);
    stepLayout->addWidget(steps_);
    layout->addWidget(stepBox, 3);

    connect(table_, &GainTable::gainsEdited, this, [this](const GainProfile& p) {
        profileName_->setText(tr("Profile: %1 (edited)").arg(QString::fromStdString(p.name)));
        emit gainsChanged(p);
    });
    connect(useBuiltin, &QPushButton::clicked, this,
            [this] { loadProfile(profiles_->currentText()); });
    connect(load, &QPushButton::clicked, this, &TuningPanel::chooseFileToLoad);
    connect(save, &QPushButton::clicked, this, &TuningPanel::chooseFileToSave);
    connect(steps_, &StepTestPanel::stepTestRequested, this, &TuningPanel::stepTestRequested);
    connect(steps_, &StepTestPanel::messageChanged, this, &TuningPanel::showMessage);
    connect(autotune_, &AutotunePanel::autotuneRequested, this, &TuningPanel::autotuneRequested);
    connect(autotune_, &AutotunePanel::applyRequested, this,
            [this](Axis axis, const PidGains& proposed) {
                GainProfile p = table_->profile();
                // The derivative filter and the limits stay the operator's; only the gains move.
                PidGains& g = p[axis];
                g.kp = proposed.kp;
                g.ki = proposed.ki;
                g.kd = proposed.kd;
                setGains(p);
                profileName_->setText(
                    tr("Profile: %1 (auto-tuned)").arg(QString::fromStdString(p.name)));
                emit gainsChanged(p);
            });
}

void TuningPanel::setGains(const GainProfile& profile) {
    table_->setProfile(profile);
    // The rate matters: the same gains behave differently at another loop rate.
    profileName_->setText(tr("Profile: %1, loops at %2 Hz")
                              .arg(QString::fromStdString(profile.name))
                              .arg(profile.rateHz, 0, 'g', 4));
}

GainProfile TuningPanel::gains() const { return table_->profile(); }

void TuningPanel::showSnapshot(const SessionSnapshot& snapshot) {
    steps_->showStepRun(snapshot.stepRun);
    if (autotune_->showAutotune(snapshot.autotuneRun)) {
        const AutotuneRun& run = *snapshot.autotuneRun;
        if (run.complete && run.message.empty() && !run.predictedStep.empty())
            steps_->chart()->showPredicted(run.axis, run.predictedStep);
    }
}

Status TuningPanel::loadProfile(const QString& nameOrFile) {
    Result<GainProfile> loaded = loadGainProfile(nameOrFile.toStdString());
    if (!loaded) {
        showMessage(QString::fromStdString(loaded.error()), true);
        return loaded.status();
    }
    setGains(loaded.value());
    showMessage(tr("Loaded %1").arg(nameOrFile), false);
    emit gainsChanged(loaded.value());
    return Status::success();
}

Status TuningPanel::saveProfile(const QString& path) {
    GainProfile p = table_->profile();
    p.name = QFileInfo(path).completeBaseName().toStdString();
    const Status s = saveGainProfileFile(p, path.toStdString());
    if (s) {
        setGains(p);
        showMessage(tr("Saved %1").arg(path), false);
    } else {
        showMessage(QString::fromStdString(s.message()), true);
    }
    return s;
}

void TuningPanel::chooseFileToLoad() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Load gain profile"), settings_.gainProfileFolder, tr("Gain profiles (*.json)"));
    if (path.isEmpty()) return;
    settings_.gainProfileFolder = QFileInfo(path).absolutePath();
    loadProfile(path);
}

void TuningPanel::chooseFileToSave() {
    const QString suggested =
        QDir(settings_.gainProfileFolder)
            .filePath(QString::fromStdString(table_->profile().name) + QStringLiteral(".json"));
    QString path = QFileDialog::getSaveFileName(this, tr("Save gain profile"), suggested,
                                                tr("Gain profiles (*.json)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(QStringLiteral(".json"))) path += QStringLiteral(".json");
    settings_.gainProfileFolder = QFileInfo(path).absolutePath();
    saveProfile(path);
}

void TuningPanel::showMessage(const QString& text, bool isError) {
    message_->setText(text);
    message_->setStyleSheet(isError ? "color: #ff6b6b;" : "color: #9ccc9c;");
}

QString TuningPanel::message() const { return message_->text(); }

void TuningPanel::resizeEvent(QResizeEvent* event) {
    const auto direction = event->size().width() < kSideBySideMinWidth ? QBoxLayout::TopToBottom
                                                                       : QBoxLayout::LeftToRight;
    if (columns_->direction() != direction) columns_->setDirection(direction);
    QWidget::resizeEvent(event);
}

}  // namespace vgr::ui
