#include "ui/CoverageBars.h"

#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>

#include <algorithm>
#include <cmath>

namespace vgr::ui {

CoverageBars::CoverageBars(QWidget* parent) : QWidget(parent) {
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    const QString names[4] = {tr("X"), tr("Y"), tr("Size"), tr("Skew")};
    const QString tips[4] = {tr("Where the board has been across the image"),
                             tr("Where the board has been down the image"),
                             tr("How much of the image the board has filled, near and far"),
                             tr("How far the board has been tilted from facing the camera")};
    for (int i = 0; i < 4; ++i) {
        auto* label = new QLabel(names[i], this);
        auto* bar = new QProgressBar(this);
        bar->setRange(0, 100);
        bar->setObjectName(QStringLiteral("Coverage%1").arg(names[i]));
        bar->setToolTip(tips[i]);
        label->setToolTip(tips[i]);
        grid->addWidget(label, i, 0);
        grid->addWidget(bar, i, 1);
        bars_[static_cast<std::size_t>(i)] = bar;
    }
    setProgress({0, 0, 0, 0});
}

void CoverageBars::setProgress(const std::array<double, 4>& progress) {
    for (std::size_t i = 0; i < 4; ++i) {
        const int value = static_cast<int>(std::lround(100.0 * std::clamp(progress[i], 0.0, 1.0)));
        bars_[i]->setValue(value);
        bars_[i]->setStyleSheet(value >= 100
                                    ? QStringLiteral("QProgressBar { text-align: center; } "
                                                     "QProgressBar::chunk { background: #2e9e55; }")
                                    : QString());
    }
}

std::array<int, 4> CoverageBars::percent() const {
    std::array<int, 4> out{};
    for (std::size_t i = 0; i < 4; ++i) out[i] = bars_[i]->value();
    return out;
}

}  // namespace vgr::ui
