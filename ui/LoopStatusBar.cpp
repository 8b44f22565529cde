#include "ui/LoopStatusBar.h"

#include <QLabel>
#include <QStatusBar>

namespace vgr::ui {
namespace {

const char* kNormal = "";
const char* kWarn = "color: #ffb74d; font-weight: bold;";
const char* kBad = "color: #ff6b6b; font-weight: bold;";

QString robotModeLabel(RobotMode mode) {
    switch (mode) {
        case RobotMode::Disconnected:
            return LoopStatusBar::tr("disconnected");
        case RobotMode::Idle:
            return LoopStatusBar::tr("idle");
        case RobotMode::Moving:
            return LoopStatusBar::tr("moving");
        case RobotMode::Fault:
            return LoopStatusBar::tr("fault");
    }
    return {};
}

}  // namespace

LoopStatusBar::LoopStatusBar(QStatusBar* bar) : QObject(bar), bar_(bar) {
    camera_ = addField(tr("Frames per second delivered by the camera"), tr("Camera 000.0 fps"));
    perception_ =
        addField(tr("Time perception took for the newest frame"), tr("Perception 000.0 ms"));
    control_ = addField(tr("Control loop rate and its jitter (standard deviation of the period)"),
                        tr("Control 0000.0 Hz ± 00.00 ms"));
    latency_ = addField(tr("From image capture to the robot command computed from it"),
                        tr("Latency 0000 ms"));
    robot_ = addField(tr("Robot link health and robot mode"), tr("Robot: link DOWN, disconnected"));
    counters_ = addField(tr("Commands limited by the safety limits, and ticks the watchdog held "
                            "because the observation or robot state was stale"),
                         tr("Clamped 000000 · Holds 000000"));
}

QLabel* LoopStatusBar::addField(const QString& tip, const QString& widest) {
    auto* label = new QLabel(bar_);
    label->setToolTip(tip);
    // Fixed widths: figures that change every frame must not make the bar jump or get cut.
    label->setMinimumWidth(label->fontMetrics().horizontalAdvance(widest) + 20);
    bar_->addPermanentWidget(label);
    return label;
}

void LoopStatusBar::showSnapshot(const SessionSnapshot& s) {
    const LoopStats& st = s.stats;
    camera_->setText(tr("Camera %1 fps").arg(st.cameraFps, 0, 'f', 1));
    camera_->setStyleSheet(st.cameraFps < 1.0 ? kBad : kNormal);
    perception_->setText(tr("Perception %1 ms").arg(st.perceptionMs, 0, 'f', 1));
    control_->setText(tr("Control %1 Hz ± %2 ms")
                          .arg(st.controlRateHz, 0, 'f', 1)
                          .arg(st.controlJitterMs, 0, 'f', 2));
    control_->setStyleSheet(st.controlRateHz < 1.0 ? kBad : kNormal);
    latency_->setText(tr("Latency %1 ms").arg(st.cameraToCommandLatencyMs, 0, 'f', 0));
    latency_->setStyleSheet(st.cameraToCommandLatencyMs > 150.0 ? kWarn : kNormal);
    const RobotState& r = s.robot;
    robot_->setText(tr("Robot: link %1, %2")
                        .arg(r.linkHealthy ? tr("OK") : tr("DOWN"), robotModeLabel(r.mode)));
    robot_->setStyleSheet(!r.linkHealthy || r.mode == RobotMode::Fault ? kBad : kNormal);
    counters_->setText(tr("Clamped %1 · Holds %2").arg(s.clampedCommands).arg(s.watchdogHolds));
}

QString LoopStatusBar::summary() const {
    return QStringList{camera_->text(),  perception_->text(), control_->text(),
                       latency_->text(), robot_->text(),      counters_->text()}
        .join(QStringLiteral(" | "));
}

}  // namespace vgr::ui
