#include "ui/RecordControls.h"

#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QSettings>
#include <QToolButton>

namespace vgr::ui {

namespace {

const char* kFolderKey = "recording/folder";

QString clock(double seconds) {
    const int s = static_cast<int>(seconds);
    return QStringLiteral("%1:%2")
        .arg(s / 60, 2, 10, QLatin1Char('0'))
        .arg(s % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

RecordControls::RecordControls(QSettings& store, QWidget* parent) : QWidget(parent), store_(store) {
    setObjectName("RecordControls");
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 0, 4, 0);
    button_ = new QToolButton(this);
    button_->setObjectName("RecordButton");
    button_->setText(tr("Record"));
    button_->setCheckable(true);
    button_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    button_->setIcon(QIcon(QStringLiteral(":/icons/record.svg")));
    button_->setToolTip(
        tr("Record the live camera into a new folder, in the layout --record writes and "
           "playback reads (Cell → Record… chooses where)"));
    connect(button_, &QToolButton::clicked, this, &RecordControls::onButton);
    layout->addWidget(button_);
    status_ = new QLabel(this);
    status_->setObjectName("RecordStatus");
    // Wide enough for "REC 59:59 · 99,999 frames · 999.9 GB" at once: the figures change
    // every frame and must not make the tool bar jump.
    status_->setMinimumWidth(
        status_->fontMetrics().horizontalAdvance(tr("REC 00:00 · frames: 00000 · 000.0 MiB")) + 16);
    layout->addWidget(status_);
    setRecorder(nullptr);
}

void RecordControls::setRecorder(SessionRecorder* recorder) {
    recorder_ = recorder;
    wasActive_ = false;
    shownTake_ = recorder ? recorder->recordingProgress().take : 0;
    button_->setEnabled(recorder != nullptr);
    button_->setChecked(false);
    status_->clear();
    status_->setStyleSheet({});
}

bool RecordControls::recording() const {
    return recorder_ && recorder_->recordingProgress().active;
}

bool RecordControls::startUnder(const QString& parent) {
    if (!recorder_) return false;
    const QString name = QStringLiteral("recording-%1")
                             .arg(QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss"));
    QString dir = QDir(parent).filePath(name);
    for (int n = 2; QFileInfo::exists(dir); ++n)
        dir = QDir(parent).filePath(name + "-" + QString::number(n));
    const Status s = recorder_->startRecording(QDir::toNativeSeparators(dir).toStdString());
    if (!s) {
        button_->setChecked(false);
        status_->setText(tr("Not recording"));
        status_->setToolTip(QString::fromStdString(s.message()));
        emit message(tr("Recording not started: %1").arg(QString::fromStdString(s.message())));
        return false;
    }
    store_.setValue(kFolderKey, parent);
    lastDir_ = dir;
    button_->setChecked(true);
    status_->setToolTip(dir);
    emit message(tr("Recording into %1").arg(dir));
    refresh();
    return true;
}

void RecordControls::chooseFolderAndStart() {
    if (!recorder_) return;
    const QString parent = QFileDialog::getExistingDirectory(
        this, tr("Record into a new folder under"), store_.value(kFolderKey).toString());
    if (parent.isEmpty()) {
        button_->setChecked(recording());
        return;
    }
    startUnder(parent);
}

void RecordControls::stop() {
    if (recorder_) recorder_->stopRecording();
    refresh();
}

void RecordControls::onButton() {
    if (recording()) {
        stop();
        return;
    }
    const QString parent = store_.value(kFolderKey).toString();
    if (parent.isEmpty() || !QDir(parent).exists())
        chooseFolderAndStart();
    else
        startUnder(parent);
}

void RecordControls::refresh() {
    if (!recorder_) return;
    const RecordingProgress p = recorder_->recordingProgress();
    if (p.take == 0 || (p.take == shownTake_ && !p.active && !wasActive_)) return;
    const QString figures =
        tr("%1 · frames: %n · %2", "elapsed time, frames, size on disk", p.frames)
            .arg(clock(p.elapsedS), QLocale().formattedDataSize(qint64(p.bytes), 1));
    if (p.active) {
        status_->setText(tr("REC %1").arg(figures));
        status_->setStyleSheet(QStringLiteral("QLabel { color: #ff6b6b; font-weight: bold; }"));
        button_->setChecked(true);
    } else {
        button_->setChecked(false);
        if (p.stoppedBecause.empty()) {
            status_->setText(tr("Recorded %1").arg(figures));
            status_->setStyleSheet({});
        } else {
            status_->setText(tr("Stopped: %1").arg(figures));
            status_->setStyleSheet(QStringLiteral("QLabel { color: #ffb74d; font-weight: bold; }"));
            status_->setToolTip(QString::fromStdString(p.stoppedBecause));
        }
        if (wasActive_ || p.take != shownTake_) {
            // Said once, when the recording ends.
            emit message(p.stoppedBecause.empty()
                             ? tr("Recording finished in %1 (frames: %n)", "", p.frames)
                                   .arg(QString::fromStdString(p.dir))
                             : tr("Recording stopped: %1 (frames kept: %n)", "", p.frames)
                                   .arg(QString::fromStdString(p.stoppedBecause)));
        }
    }
    wasActive_ = p.active;
    shownTake_ = p.take;
}

QString RecordControls::statusText() const { return status_->text(); }

}  // namespace vgr::ui
