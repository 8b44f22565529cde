#include "ui/CloudView.h"

#include "ui/CloudRenderer.h"

#include <QMouseEvent>
#include <QPainter>
#include <QToolButton>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace vgr::ui {

CloudView::CloudView(QWidget* parent)
    : QWidget(parent), renderer_(std::make_unique<CloudRenderer>()) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(
        tr("Point cloud, coloured by depth; target points in magenta, its plane and "
           "normal in yellow, the contour path in green. Left drag: rotate; right drag "
           "or wheel: zoom; middle drag or Shift + left drag: pan."));
    renderTimer_.setSingleShot(true);
    connect(&renderTimer_, &QTimer::timeout, this, &CloudView::renderNow);
    sinceLastRender_.start();

    resetButton_ = new QToolButton(this);
    resetButton_->setText(tr("Reset view"));
    resetButton_->setToolTip(tr("Look at the whole cloud again from behind the camera"));
    connect(resetButton_, &QToolButton::clicked, this, &CloudView::resetView);
}

CloudView::~CloudView() = default;

void CloudView::setScene(const CloudScene& scene) {
    pendingScene_ = scene;  // a frame and a few vectors: the pass over the points waits
    scheduleRender(kSceneRenderIntervalMs);
}

void CloudView::applyPendingScene() {
    if (!pendingScene_) return;
    renderer_->setScene(*pendingScene_);
    pendingScene_.reset();
    hasPoints_ = renderer_->displayedPointCount() > 0;
}

CloudRenderer& CloudView::renderer() {
    applyPendingScene();
    return *renderer_;
}

void CloudView::resetView() {
    applyPendingScene();
    renderer_->resetView();
    scheduleRender();
}

void CloudView::frameNextCloud() { renderer_->frameNextCloud(); }

void CloudView::scheduleRender(int minIntervalMs) {
    dirty_ = true;
    const int wait =
        static_cast<int>(std::max<qint64>(0, minIntervalMs - sinceLastRender_.elapsed()));
    // A view change brings forward a render that a new cloud scheduled later.
    if (renderTimer_.isActive() && renderTimer_.remainingTime() <= wait) return;
    renderTimer_.start(wait);
}

void CloudView::renderNow() {
    if (!dirty_ || !isVisible()) return;
    dirty_ = false;
    applyPendingScene();
    renderer_->setSize(size());
    lastRender_ = renderer_->render();
    ++renderCount_;
    sinceLastRender_.restart();
    update();
}

void CloudView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    if (lastRender_.isNull()) {
        painter.fillRect(rect(), CloudRenderer::backgroundColor());
    } else {
        // While a resize waits for its render, the old picture is stretched rather than torn.
        painter.drawImage(rect(), lastRender_);
    }
    if (!hasPoints_) {
        painter.setPen(QColor(170, 174, 180));
        painter.drawText(rect(), Qt::AlignCenter, tr("No point cloud yet"));
    }
}

void CloudView::resizeEvent(QResizeEvent*) {
    resetButton_->adjustSize();
    resetButton_->move(width() - resetButton_->width() - 6, 6);
    scheduleRender();
}

void CloudView::showEvent(QShowEvent*) {
    if (dirty_) scheduleRender();
}

void CloudView::mousePressEvent(QMouseEvent* event) {
    lastPos_ = event->position().toPoint();
    buttons_ = event->buttons();
}

void CloudView::mouseMoveEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    const QPoint d = pos - lastPos_;
    lastPos_ = pos;
    const bool panning = (buttons_ & Qt::MiddleButton) ||
                         ((buttons_ & Qt::LeftButton) && (event->modifiers() & Qt::ShiftModifier));
    if (panning) {
        renderer_->pan(d.x(), d.y());
    } else if (buttons_ & Qt::LeftButton) {
        renderer_->rotate(-0.4 * d.x(), 0.4 * d.y());
    } else if (buttons_ & Qt::RightButton) {
        renderer_->zoom(std::pow(1.01, -d.y()));
    } else {
        return;
    }
    scheduleRender();
}

void CloudView::mouseReleaseEvent(QMouseEvent*) { buttons_ = Qt::NoButton; }

void CloudView::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0) return;
    renderer_->zoom(std::pow(1.15, steps));
    scheduleRender();
    event->accept();
}

}  // namespace vgr::ui
