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
    link_ = addField(tr("The robot controller's link"),
                     tr("Robot: link OK, moving · EGM 192.168.125.1:6510 · 250 Hz ± 0.19 ms · "
                        "last 2 ms"));
    link_->setMinimumHeight(2 * link_->fontMetrics().height() + 2);  // two lines
    link_->hide();  // until a driver reports a link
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
    const RobotLinkStatus& l = s.link;
    link_->setVisible(!l.protocol.empty());
    // A reported link carries the robot field's text: the status bar has no room for both.
    robot_->setVisible(l.protocol.empty());
    if (!l.protocol.empty()) {
        auto orDash = [](const std::string& v) {
            return v.empty() ? QStringLiteral("–") : QString::fromStdString(v);
        };
        // Two lines: the link and its figures, then the controller's states.
        QString text =
            robot_->text() +
            tr(" · %1 %2").arg(QString::fromStdString(l.protocol), QString::fromStdString(l.peer));
        if (l.messageRateHz)
            text += tr(" · %1 Hz ± %2 ms")
                        .arg(*l.messageRateHz, 0, 'f', 0)
                        .arg(l.intervalJitterMs.value_or(0.0), 0, 'f', 2);
        text += l.sinceLastMessageMs ? tr(" · last %1 ms").arg(*l.sinceLastMessageMs, 0, 'f', 0)
                                     : tr(" · no message yet");
        text += QLatin1Char('\n') +
                tr("motors %1 · %2 %3 · %4 %5")
                    .arg(orDash(l.motors), QString::fromStdString(l.motionName), orDash(l.motion),
                         QString::fromStdString(l.programName), orDash(l.program));
        link_->setText(text);
        QString tip =
            tr("The robot controller's link: address, motors, %1 and %2 states, "
               "messages per second with the jitter of their interval, and the age of "
               "the newest message.")
                .arg(QString::fromStdString(l.motionName), QString::fromStdString(l.programName));
        if (l.replyP50Ms)
            tip += tr("\nAnswer time (message received to answer sent): median %1 ms, 99th "
                      "percentile %2 ms.")
                       .arg(*l.replyP50Ms, 0, 'f', 3)
                       .arg(l.replyP99Ms.value_or(0.0), 0, 'f', 3);
        tip += tr("\nDatagrams ignored (malformed or from another address): %1.")
                   .arg(l.rejectedDatagrams);
        link_->setToolTip(tip);
        const bool bad = !r.linkHealthy || l.motors != "on" || l.motion != "running";
        link_->setStyleSheet(bad || r.mode == RobotMode::Fault ? kBad : kNormal);
    }
    counters_->setText(tr("Clamped %1 · Holds %2").arg(s.clampedCommands).arg(s.watchdogHolds));
}

QString LoopStatusBar::linkToolTip() const { return link_->toolTip(); }

QString LoopStatusBar::summary() const {
    QStringList fields{camera_->text(), perception_->text(), control_->text(), latency_->text()};
    if (!robot_->isHidden()) fields << robot_->text();
    if (!link_->isHidden()) fields << link_->text().replace(QLatin1Char('\n'), " · ");
    fields << counters_->text();
    return fields.join(QStringLiteral(" | "));
}

}  // namespace vgr::ui
