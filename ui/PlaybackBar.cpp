#include "ui/PlaybackBar.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QToolButton>

namespace vgr::ui {

namespace {

QToolButton* transportButton(QWidget* parent, const char* icon, const QString& tip) {
    auto* b = new QToolButton(parent);
    b->setIcon(QIcon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(icon))));
    b->setIconSize(QSize(20, 20));
    b->setToolTip(tip);
    b->setAutoRaise(true);
    return b;
}

}  // namespace

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
    setObjectName("PlaybackBar");
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    back_ = transportButton(this, "step-back", tr("One frame back (pauses)"));
    play_ = transportButton(this, "pause", tr("Pause"));
    play_->setObjectName("PlayPause");
    forward_ = transportButton(this, "step-forward", tr("One frame forward (pauses)"));
    speed_ = new QComboBox(this);
    speed_->setToolTip(tr("Playback speed, times the recorded frame rate"));
    for (double s : {0.25, 0.5, 1.0, 2.0, 4.0})
        speed_->addItem(tr("%1×").arg(QLocale().toString(s)), s);
    speed_->addItem(tr("As fast as possible"), 0.0);
    speed_->setCurrentIndex(2);
    position_ = new QSlider(Qt::Horizontal, this);
    position_->setToolTip(tr("Position in the recording: drag, click or use the arrow keys"));
    position_->setMinimum(0);
    where_ = new QLabel(this);
    where_->setMinimumWidth(where_->fontMetrics().horizontalAdvance(
                                tr("Frame %1 of %2 · %3").arg(99999).arg(99999).arg("000000.pcd")) +
                            12);
    problem_ = new QLabel(this);
    problem_->setObjectName("PlaybackProblem");
    problem_->setStyleSheet(QStringLiteral("QLabel { color: #ffb74d; }"));
    problem_->setWordWrap(true);
    for (QWidget* w : {static_cast<QWidget*>(back_), static_cast<QWidget*>(play_),
                       static_cast<QWidget*>(forward_), static_cast<QWidget*>(speed_)})
        layout->addWidget(w);
    layout->addWidget(position_, 2);
    layout->addWidget(where_);
    layout->addWidget(problem_, 1);

    connect(play_, &QToolButton::clicked, this, [this] {
        if (!transport_) return;
        if (transport_->playbackState().playing)
            transport_->pause();
        else
            transport_->play();
        refresh();
    });
    connect(back_, &QToolButton::clicked, this, [this] {
        if (transport_) transport_->step(-1);
    });
    connect(forward_, &QToolButton::clicked, this, [this] {
        if (transport_) transport_->step(+1);
    });
    connect(speed_, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (transport_) transport_->setSpeed(speed_->itemData(i).toDouble());
    });
    // The operator's moves only (a drag, a click on the groove, the keys), not the bar following
    // the playback.
    const auto seekToSlider = [this] {
        if (!transport_) return;
        seeking_ = static_cast<std::size_t>(position_->sliderPosition());
        seekingSince_.start();
        transport_->seek(*seeking_);
    };
    connect(position_, &QSlider::actionTriggered, this, [this, seekToSlider](int) {
        if (!position_->isSliderDown()) seekToSlider();
    });
    connect(position_, &QSlider::sliderReleased, this, seekToSlider);
    setTransport(nullptr);
}

void PlaybackBar::setTransport(PlaybackTransport* transport) {
    transport_ = transport;
    damagedSeen_ = 0;
    problem_->clear();
    setVisible(transport != nullptr);
    if (transport) {
        transport->setSpeed(speed_->currentData().toDouble());
        refresh();
    }
}

void PlaybackBar::refresh() {
    if (!transport_) return;
    const PlaybackState s = transport_->playbackState();
    play_->setIcon(QIcon(s.playing ? QStringLiteral(":/icons/pause.svg")
                                   : QStringLiteral(":/icons/play.svg")));
    play_->setToolTip(s.playing ? tr("Pause") : tr("Play"));
    if (s.count > 0) position_->setMaximum(static_cast<int>(s.count) - 1);
    if (seeking_ && (s.index == *seeking_ || seekingSince_.elapsed() > 2000)) seeking_.reset();
    if (!position_->isSliderDown() && !seeking_) {
        const QSignalBlocker quiet(position_);
        position_->setValue(static_cast<int>(s.index));
    }
    where_->setText(tr("Frame %1 of %2 · %3")
                        .arg(s.index + 1)
                        .arg(s.count)
                        .arg(QString::fromStdString(s.frameFile)));
    if (s.damagedFrames != damagedSeen_) {
        damagedSeen_ = s.damagedFrames;
        const QString problem =
            tr("Damaged frame skipped: %1").arg(QString::fromStdString(s.lastProblem));
        problem_->setText(problem);
        problem_->setToolTip(problem);
        emit damagedFrame(problem);
    }
}

QString PlaybackBar::positionText() const { return where_->text(); }
QString PlaybackBar::problemText() const { return problem_->text(); }

}  // namespace vgr::ui
