#include "ui/ModeBar.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QToolButton>

namespace vgr::ui {

QString modeLabel(OperatorMode mode) {
    switch (mode) {
        case OperatorMode::Idle:
            return ModeBar::tr("Idle");
        case OperatorMode::Tracking:
            return ModeBar::tr("Tracking");
        case OperatorMode::TargetLost:
            return ModeBar::tr("Target lost");
        case OperatorMode::ContourApproach:
            return ModeBar::tr("Contour: approaching start");
        case OperatorMode::ContourRunning:
            return ModeBar::tr("Contour running");
        case OperatorMode::StepTest:
            return ModeBar::tr("Step test");
        case OperatorMode::AutoTune:
            return ModeBar::tr("Auto-tune");
        case OperatorMode::Calibrating:
            return ModeBar::tr("Calibrating");
        case OperatorMode::Fault:
            return ModeBar::tr("FAULT");
    }
    return ModeBar::tr("Unknown");
}

QColor modeColor(OperatorMode mode) {
    switch (mode) {
        case OperatorMode::Idle:
            return {88, 92, 98};
        case OperatorMode::Tracking:
            return {36, 140, 70};
        case OperatorMode::TargetLost:
            return {200, 120, 20};
        case OperatorMode::ContourApproach:
        case OperatorMode::ContourRunning:
            return {40, 110, 190};
        case OperatorMode::StepTest:
        case OperatorMode::AutoTune:
            return {130, 80, 180};
        case OperatorMode::Calibrating:
            return {20, 140, 150};
        case OperatorMode::Fault:
            return {200, 30, 30};
    }
    return {88, 92, 98};
}

QString holdWarning(const SessionSnapshot& s) {
    const bool moving = s.mode == OperatorMode::Tracking || s.mode == OperatorMode::TargetLost ||
                        s.mode == OperatorMode::ContourRunning ||
                        s.mode == OperatorMode::StepTest || s.mode == OperatorMode::AutoTune;
    if (!moving || s.holds.fraction < kHoldWarningFraction) return {};
    const QString source =
        s.holds.robotState ? ModeBar::tr("robot state") : ModeBar::tr("camera data");
    const QString age =
        s.holds.lastAgeMs > 1e4
            ? ModeBar::tr("no %1").arg(source)
            : ModeBar::tr("%1 %2 ms old").arg(source).arg(s.holds.lastAgeMs, 0, 'f', 0);
    return ModeBar::tr("Robot held %1 % of the time: %2 (limit %3 ms)")
        .arg(100.0 * s.holds.fraction, 0, 'f', 0)
        .arg(age)
        .arg(s.holds.limitMs, 0, 'f', 0);
}

ModeBar::ModeBar(QWidget* parent) : QWidget(parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 4, 6, 4);
    layout->setSpacing(8);

    modes_ = new QButtonGroup(this);
    modes_->setExclusive(true);
    const struct {
        PickMode mode;
        QString text;
        QString tip;
    } entries[] = {
        {PickMode::Track, tr("Track"),
         tr("A click on the image selects the target (height sampled in a 5×5 window) and the "
            "robot follows it")},
        {PickMode::Contour, tr("Contour"),
         tr("The first click sets the start point, the second the end point; later clicks "
            "move the nearer point. Start runs the path")},
        {PickMode::Step, tr("Step test"),
         tr("Start runs the step test set up in the tuning panel; the other axes are held")},
    };
    for (const auto& e : entries) {
        auto* b = new QToolButton(this);
        b->setText(e.text);
        b->setToolTip(e.tip);
        b->setCheckable(true);
        b->setMinimumSize(96, 40);
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        modes_->addButton(b, static_cast<int>(e.mode));
        layout->addWidget(b);
    }
    modes_->button(static_cast<int>(PickMode::Track))->setChecked(true);
    connect(modes_, &QButtonGroup::idClicked, this,
            [this](int id) { setPickMode(static_cast<PickMode>(id)); });

    startOnSelect_ = new QCheckBox(tr("Start on click"), this);
    startOnSelect_->setToolTip(
        tr("Checked: tracking starts as soon as the target is clicked "
           "(as in the paper). Unchecked: a click only selects; Start "
           "begins tracking"));
    startOnSelect_->setChecked(true);
    connect(startOnSelect_, &QCheckBox::toggled, this, &ModeBar::startOnSelectToggled);
    layout->addWidget(startOnSelect_);

    clearContour_ = new QToolButton(this);
    clearContour_->setText(tr("Clear points"));
    clearContour_->setToolTip(tr("Forget the contour start and end points and pick them again"));
    clearContour_->setMinimumHeight(40);
    connect(clearContour_, &QToolButton::clicked, this, &ModeBar::clearContourClicked);
    layout->addWidget(clearContour_);

    movePlate_ = new QToolButton(this);
    movePlate_->setText(tr("Move plate"));
    movePlate_->setCheckable(true);
    movePlate_->setMinimumHeight(40);
    movePlate_->setToolTip(
        tr("Simulated cell: drag on the image to move the hand-held target, "
           "as the operator moved the Perspex plate in the paper"));
    connect(movePlate_, &QToolButton::toggled, this, &ModeBar::movePlateToggled);
    layout->addWidget(movePlate_);

    start_ = new QPushButton(tr("Start"), this);
    start_->setMinimumSize(110, 44);
    start_->setStyleSheet(
        "QPushButton { background: #2e7d46; color: white; font-weight: bold;"
        " border-radius: 4px; } QPushButton:disabled { background: #3b4a40;"
        " color: #8a948c; }");
    connect(start_, &QPushButton::clicked, this, &ModeBar::startClicked);
    layout->addWidget(start_);

    layout->addSpacing(12);
    state_ = new QLabel(this);
    state_->setObjectName("ModeBarState");
    state_->setMinimumWidth(260);
    // A long reason (a failed pick, a lost target) wraps onto a second line instead of being
    // cut at the window's edge: two lines fit the height of the STOP button.
    state_->setWordWrap(true);
    state_->setMinimumHeight(56);
    state_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    layout->addWidget(state_, 1);

    stop_ = new QPushButton(tr("STOP"), this);
    stop_->setMinimumSize(190, 56);
    stop_->setFocusPolicy(Qt::NoFocus);  // Space must stop, never press a focused button
    stop_->setToolTip(tr("Stop the robot now (Esc or Space). Always available"));
    stop_->setStyleSheet(
        "QPushButton { background: #c62828; color: white; font-size: 22px;"
        " font-weight: bold; border: 2px solid #ff8a80; border-radius: 6px; }"
        " QPushButton:pressed { background: #8e0000; }");
    connect(stop_, &QPushButton::pressed, this, &ModeBar::stopClicked);
    layout->addWidget(stop_);

    setState(OperatorMode::Idle, {});
    updateForMode();
}

void ModeBar::setPickMode(PickMode mode) {
    if (auto* b = modes_->button(static_cast<int>(mode))) b->setChecked(true);
    if (mode == pickMode_) return;
    pickMode_ = mode;
    updateForMode();
    emit pickModeChanged(mode);
}

void ModeBar::updateForMode() {
    startOnSelect_->setVisible(pickMode_ == PickMode::Track);
    clearContour_->setVisible(pickMode_ == PickMode::Contour);
    switch (pickMode_) {
        case PickMode::Track:
            start_->setToolTip(tr("Start tracking the selected target"));
            break;
        case PickMode::Contour:
            start_->setToolTip(tr("Run the contour from the start point to the end point"));
            break;
        case PickMode::Step:
            start_->setToolTip(tr("Run the step test set up in the tuning panel"));
            break;
    }
}

namespace {

// The control stage's fixed details (core/runtime/ControlStage), the ones an operator reads
// most, in the window's language. Details made of a reason (why a target was lost or not
// selected, a fault) are diagnostics from the core and stay English.
QString translatedRuntimeDetail(const QString& detail) {
    static const char* const kFixed[] = {
        QT_TRANSLATE_NOOP("vgr::ui::ModeBar", "select a target"),
        QT_TRANSLATE_NOOP("vgr::ui::ModeBar", "recording"),
        QT_TRANSLATE_NOOP("vgr::ui::ModeBar", "relay running"),
        QT_TRANSLATE_NOOP("vgr::ui::ModeBar", "contour: settling over the end point"),
        QT_TRANSLATE_NOOP("vgr::ui::ModeBar", "contour finished: reached the end point"),
        QT_TRANSLATE_NOOP("vgr::ui::ModeBar", "step test finished"),
        QT_TRANSLATE_NOOP("vgr::ui::ModeBar", "calibration moves done: back at the start pose"),
    };
    for (const char* fixed : kFixed)
        if (detail == QLatin1String(fixed)) return ModeBar::tr(fixed);
    return detail;
}

}  // namespace

// The runtime's details often begin with the mode in its own words ("idle: select a target",
// "target lost: …"); after the mode's label that would say it twice.
QString detailWithoutMode(OperatorMode mode, const QString& detail) {
    for (const QString& said : {modeLabel(mode), QString::fromLatin1(toString(mode))}) {
        if (said.isEmpty() || !detail.startsWith(said, Qt::CaseInsensitive)) continue;
        const QString rest = detail.mid(said.size());
        if (rest.isEmpty()) return {};
        if (rest.startsWith(QLatin1Char(':')) || rest.startsWith(QLatin1Char(' ')))
            return translatedRuntimeDetail(rest.mid(1).trimmed());
    }
    return translatedRuntimeDetail(detail);
}

void ModeBar::setState(OperatorMode mode, const QString& detail, const QString& note) {
    QStringList parts;
    const QString rest = detailWithoutMode(mode, detail);
    if (!rest.isEmpty()) parts << rest;
    if (!note.isEmpty()) parts << note;
    const QString text = parts.isEmpty()
                             ? modeLabel(mode)
                             : QStringLiteral("%1 — %2").arg(modeLabel(mode), parts.join("; "));
    state_->setText(text);
    // The whole text, also in the tooltip, for a reader who wants it in one line.
    state_->setToolTip(tr("What the cell is doing now, and why when it is not:\n%1").arg(text));
    state_->setStyleSheet(QStringLiteral("QLabel { background: %1; color: white; font-size: 16px;"
                                         " font-weight: bold; padding: 4px 12px;"
                                         " border-radius: 4px; }")
                              .arg(modeColor(mode).name()));
}

void ModeBar::setStartOnSelect(bool startAtOnce) { startOnSelect_->setChecked(startAtOnce); }
bool ModeBar::startOnSelect() const { return startOnSelect_->isChecked(); }

void ModeBar::setCanMovePlate(bool can) {
    movePlate_->setVisible(can);
    if (!can) movePlate_->setChecked(false);
}

void ModeBar::setStartEnabled(bool enabled) { start_->setEnabled(enabled); }

QString ModeBar::stateText() const { return state_->text(); }

}  // namespace vgr::ui
