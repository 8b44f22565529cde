#include "ui/AutotunePanel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

#include <algorithm>
#include <cmath>

namespace vgr::ui {

AutotunePanel::AutotunePanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QGridLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    axis_ = new QComboBox(this);
    for (Axis a : kAllAxes)
        axis_->addItem(QString::fromLatin1(axisName(a).data(), int(axisName(a).size())),
                       static_cast<int>(a));
    axis_->setToolTip(tr("The axis to identify with a relay experiment"));
    start_ = new QPushButton(tr("Auto-tune"), this);
    start_->setToolTip(
        tr("Run a relay experiment on this axis (the robot oscillates a little "
           "around the current target) and propose gains"));
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 100);
    progress_->setValue(0);
    progress_->setToolTip(tr("Progress of the relay experiment"));
    result_ = new QLabel(tr("No auto-tune run yet"), this);
    result_->setWordWrap(true);
    result_->setToolTip(
        tr("Ultimate gain Ku and period Tu found by the relay, and the gains "
           "proposed from them; the dotted curve in the chart is their "
           "predicted step response"));
    apply_ = new QPushButton(tr("Apply"), this);
    apply_->setEnabled(false);
    apply_->setToolTip(tr("Put the proposed gains into the table and the running loop"));
    layout->addWidget(axis_, 0, 0);
    layout->addWidget(start_, 0, 1);
    layout->addWidget(progress_, 0, 2);
    layout->addWidget(apply_, 0, 3);
    layout->addWidget(result_, 1, 0, 1, 4);
    layout->setColumnStretch(2, 1);

    connect(start_, &QPushButton::clicked, this,
            [this] { emit autotuneRequested(static_cast<Axis>(axis_->currentData().toInt())); });
    connect(apply_, &QPushButton::clicked, this, [this] {
        if (shown_ && shown_->complete && shown_->message.empty())
            emit applyRequested(shown_->axis, shown_->proposed);
    });
}

bool AutotunePanel::showAutotune(const std::shared_ptr<const AutotuneRun>& run) {
    if (!run || run == shown_) return false;
    shown_ = run;
    progress_->setValue(static_cast<int>(std::lround(std::clamp(run->progress, 0.0, 1.0) * 100)));
    const QString axis =
        QString::fromLatin1(axisName(run->axis).data(), int(axisName(run->axis).size()));
    const bool failed = !run->message.empty();
    if (!run->complete) {
        result_->setText(failed ? QString::fromStdString(run->message)
                                : tr("Relay experiment on %1 running…").arg(axis));
        apply_->setEnabled(false);
    } else if (failed) {
        result_->setText(
            tr("Auto-tune of %1 failed: %2").arg(axis, QString::fromStdString(run->message)));
        result_->setStyleSheet("color: #ff6b6b;");
        apply_->setEnabled(false);
    } else {
        const PidGains& g = run->proposed;
        result_->setStyleSheet({});
        result_->setText(tr("%1: Ku = %2, Tu = %3 s  →  proposed Kp %4, Ki %5, Kd %6")
                             .arg(axis)
                             .arg(run->ultimateGain, 0, 'g', 4)
                             .arg(run->ultimatePeriodS, 0, 'f', 2)
                             .arg(g.kp, 0, 'g', 4)
                             .arg(g.ki, 0, 'g', 4)
                             .arg(g.kd, 0, 'g', 4));
        apply_->setEnabled(true);
    }
    return true;
}

QString AutotunePanel::resultText() const { return result_->text(); }

}  // namespace vgr::ui
