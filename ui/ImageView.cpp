#include "ui/ImageView.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace vgr::ui {
namespace {

constexpr double kMinZoom = 0.5;
constexpr double kMaxZoom = 32.0;
constexpr int kClickTolerancePx = 4;  // a press that moves less than this is a click, not a drag

const QColor kCrosshairRed(255, 40, 40);
const QColor kTargetRed(255, 30, 30);
const QColor kBlobYellow(255, 210, 60);
const QColor kChosenGreen(80, 230, 120);
const QColor kPredictedCyan(60, 220, 255);
const QColor kMajorAxis(255, 150, 40);
const QColor kMinorAxis(120, 160, 255);
const QColor kMaskTint(0, 200, 255, 90);

}  // namespace

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
    setMouseTracking(false);
    setFocusPolicy(Qt::ClickFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(
        tr("Left image. Click to pick. Wheel: zoom about the cursor; right or middle "
           "drag: pan; right double-click: fit the whole image."));
}

void ImageView::setImage(const QImage& image) {
    const bool sizeChanged = image.size() != image_.size();
    image_ = image;
    if (sizeChanged) resetView();
    update();
}

void ImageView::setOverlay(ImageOverlay overlay) {
    if (overlay.bandPassMask.cacheKey() != overlay_.bandPassMask.cacheKey()) {
        tintedMask_ = QImage();
        const QImage& mask = overlay.bandPassMask;
        if (!mask.isNull() && mask.format() == QImage::Format_Grayscale8) {
            tintedMask_ = QImage(mask.size(), QImage::Format_ARGB32_Premultiplied);
            tintedMask_.fill(Qt::transparent);
            const QRgb tint = qPremultiply(kMaskTint.rgba());
            for (int y = 0; y < mask.height(); ++y) {
                const uchar* in = mask.constScanLine(y);
                auto* out = reinterpret_cast<QRgb*>(tintedMask_.scanLine(y));
                for (int x = 0; x < mask.width(); ++x)
                    if (in[x] != 0) out[x] = tint;
            }
        }
    }
    overlay_ = std::move(overlay);
    update();
}

void ImageView::setLayers(const OverlayLayers& layers) {
    layers_ = layers;
    update();
}

void ImageView::setBanner(const QString& text, const QColor& background) {
    if (text == bannerText_ && background == bannerColor_) return;
    bannerText_ = text;
    bannerColor_ = background;
    update();
}

double ImageView::scale() const {
    if (image_.isNull() || width() <= 0 || height() <= 0) return 1.0;
    const double fit =
        std::min(double(width()) / image_.width(), double(height()) / image_.height());
    return fit * zoom_;
}

QPointF ImageView::offset() const {
    const QPointF widgetCentre(width() / 2.0, height() / 2.0);
    return widgetCentre - centre_ * scale();
}

QPointF ImageView::widgetToImage(QPointF widgetPos) const {
    return (widgetPos - offset()) / scale();
}

QPointF ImageView::imageToWidget(QPointF imagePos) const { return imagePos * scale() + offset(); }

std::optional<QPoint> ImageView::pixelAt(QPoint widgetPos) const {
    if (image_.isNull()) return std::nullopt;
    // A widget pixel covers [x, x+1); its centre decides which image pixel it shows.
    const QPointF p = widgetToImage(QPointF(widgetPos) + QPointF(0.5, 0.5));
    const int x = static_cast<int>(std::floor(p.x()));
    const int y = static_cast<int>(std::floor(p.y()));
    if (x < 0 || y < 0 || x >= image_.width() || y >= image_.height()) return std::nullopt;
    return QPoint(x, y);
}

void ImageView::setView(double zoom, QPointF imageCentre) {
    zoom_ = std::clamp(zoom, kMinZoom, kMaxZoom);
    centre_ = imageCentre;
    clampCentre();
    update();
    emit viewChanged();
}

void ImageView::resetView() { setView(1.0, QPointF(image_.width() / 2.0, image_.height() / 2.0)); }

void ImageView::clampCentre() {
    centre_.setX(std::clamp(centre_.x(), 0.0, double(std::max(image_.width(), 0))));
    centre_.setY(std::clamp(centre_.y(), 0.0, double(std::max(image_.height(), 0))));
}

void ImageView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), QColor(22, 23, 25));
    if (image_.isNull()) {
        painter.setPen(QColor(170, 174, 180));
        painter.drawText(rect(), Qt::AlignCenter, tr("No image from the camera yet"));
        return;
    }
    const QRectF target(imageToWidget({0, 0}),
                        imageToWidget(QPointF(image_.width(), image_.height())));
    // Smooth when shrinking; nearest when magnifying so single pixels stay visible.
    painter.setRenderHint(QPainter::SmoothPixmapTransform, scale() < 1.0);
    painter.drawImage(target, image_);
    if (layers_.bandPassMask && !tintedMask_.isNull()) painter.drawImage(target, tintedMask_);
    painter.setRenderHint(QPainter::Antialiasing, true);
    drawOverlay(painter);

    if (!bannerText_.isEmpty()) {
        QFont f = font();
        f.setPointSizeF(f.pointSizeF() * 1.3);
        f.setBold(true);
        painter.setFont(f);
        const QRect textRect = painter.fontMetrics().boundingRect(bannerText_);
        const QRect box(8, 8, textRect.width() + 20, textRect.height() + 10);
        painter.setPen(Qt::NoPen);
        painter.setBrush(bannerColor_);
        painter.drawRoundedRect(box, 4, 4);
        painter.setPen(Qt::white);
        painter.drawText(box, Qt::AlignCenter, bannerText_);
    }
    if (std::abs(zoom_ - 1.0) > 1e-6) {
        painter.setFont(font());
        painter.setPen(QColor(200, 200, 200));
        painter.drawText(rect().adjusted(0, 0, -8, -6), Qt::AlignRight | Qt::AlignBottom,
                         tr("%1 %").arg(std::lround(zoom_ * 100.0)));
    }
}

void ImageView::drawOverlay(QPainter& painter) const {
    drawCrosshair(painter);
    if (layers_.blobs) drawBlobs(painter);
    if (layers_.axes) {
        if (!overlay_.majorAxis.isNull()) {
            painter.setPen(QPen(kMajorAxis, 2));
            painter.drawLine(QLineF(imageToWidget(overlay_.majorAxis.p1()),
                                    imageToWidget(overlay_.majorAxis.p2())));
        }
        if (!overlay_.minorAxis.isNull()) {
            painter.setPen(QPen(kMinorAxis, 2));
            painter.drawLine(QLineF(imageToWidget(overlay_.minorAxis.p1()),
                                    imageToWidget(overlay_.minorAxis.p2())));
        }
    }
    if (layers_.predicted && overlay_.predicted) {
        const QPointF p = imageToWidget(*overlay_.predicted);
        painter.setPen(QPen(kPredictedCyan, 1.5, Qt::DashLine));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(p, 9, 9);
        painter.drawLine(p + QPointF(-4, -4), p + QPointF(4, 4));
        painter.drawLine(p + QPointF(-4, 4), p + QPointF(4, -4));
    }
    if (overlay_.targetBox) {
        const QRectF box(imageToWidget(overlay_.targetBox->topLeft()),
                         imageToWidget(overlay_.targetBox->bottomRight()));
        painter.setPen(QPen(kTargetRed, 3));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(box);
    }
    if (overlay_.targetCentroid) {
        const QPointF c = imageToWidget(*overlay_.targetCentroid);
        painter.setPen(QPen(kTargetRed, 2));
        painter.setBrush(kTargetRed);
        painter.drawEllipse(c, 3, 3);
    }
    if (overlay_.selectedPixel) {
        // The 5×5 window the height is sampled from at the pick (section 3.1 of the paper).
        const QPointF tl = imageToWidget(*overlay_.selectedPixel - QPointF(2, 2));
        const QPointF br = imageToWidget(*overlay_.selectedPixel + QPointF(3, 3));
        painter.setPen(QPen(kBlobYellow, 1.5));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(QRectF(tl, br).adjusted(-2, -2, 2, 2));
    }
    drawContour(painter);
}

void ImageView::drawCrosshair(QPainter& painter) const {
    const QPointF c = imageToWidget(
        overlay_.holdPoint.value_or(QPointF(image_.width() / 2.0, image_.height() / 2.0)));
    const double arm = std::max(14.0, 0.06 * image_.width() * scale());
    const double gap = 5.0;
    painter.setPen(QPen(kCrosshairRed, 2));
    painter.drawLine(QPointF(c.x() - arm, c.y()), QPointF(c.x() - gap, c.y()));
    painter.drawLine(QPointF(c.x() + gap, c.y()), QPointF(c.x() + arm, c.y()));
    painter.drawLine(QPointF(c.x(), c.y() - arm), QPointF(c.x(), c.y() - gap));
    painter.drawLine(QPointF(c.x(), c.y() + gap), QPointF(c.x(), c.y() + arm));
}

void ImageView::drawBlobs(QPainter& painter) const {
    QFont small = font();
    small.setPointSizeF(std::max(7.0, small.pointSizeF() * 0.9));
    painter.setFont(small);
    for (const OverlayBlob& blob : overlay_.blobs) {
        const QColor color = blob.chosen ? kChosenGreen : kBlobYellow;
        const QRectF box(imageToWidget(blob.bbox.topLeft()),
                         imageToWidget(blob.bbox.bottomRight()));
        painter.setPen(QPen(color, 1.5, blob.chosen ? Qt::SolidLine : Qt::DashLine));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(box);
        QString label = tr("#%1  %2").arg(blob.id).arg(blob.score, 0, 'f', 2);
        if (!blob.reason.isEmpty()) label += QStringLiteral("  ") + blob.reason;
        drawLabel(painter, box.bottomLeft() + QPointF(0, 3), label, color);
    }
    if (!overlay_.chosenReason.isEmpty())
        drawLabel(painter, QPointF(8, height() - 28), overlay_.chosenReason, kChosenGreen);
}

void ImageView::drawContour(QPainter& painter) const {
    if (!overlay_.contourStart) return;
    const QPointF s = imageToWidget(*overlay_.contourStart);
    if (overlay_.contourEnd) {
        const QPointF e = imageToWidget(*overlay_.contourEnd);
        painter.setPen(QPen(QColor(255, 255, 255, 220), 2, Qt::DashLine));
        painter.drawLine(s, e);
        painter.setPen(QPen(kTargetRed, 2));
        painter.setBrush(QColor(255, 30, 30, 90));
        painter.drawEllipse(e, 7, 7);
        drawLabel(painter, e + QPointF(9, -9), tr("End"), kTargetRed);
    }
    painter.setPen(QPen(kChosenGreen, 2));
    painter.setBrush(QColor(80, 230, 120, 90));
    painter.drawEllipse(s, 7, 7);
    drawLabel(painter, s + QPointF(9, -9), tr("Start"), kChosenGreen);
}

void ImageView::drawLabel(QPainter& painter, QPointF at, const QString& text,
                          const QColor& color) const {
    const QRectF textRect = painter.fontMetrics().boundingRect(text);
    const QRectF box(at, QSizeF(textRect.width() + 8, textRect.height() + 4));
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0, 0, 0, 170));
    painter.drawRect(box);
    painter.setPen(color);
    painter.drawText(box, Qt::AlignCenter, text);
}

void ImageView::mousePressEvent(QMouseEvent* event) {
    pressPos_ = lastPos_ = event->position().toPoint();
    pressButton_ = event->button();
    dragged_ = false;
    if (pressButton_ == Qt::LeftButton && interaction_ == Interaction::DragHandTarget) {
        if (const auto px = pixelAt(pressPos_)) emit handTargetDragged(*px);
    }
    if (pressButton_ != Qt::LeftButton) setCursor(Qt::ClosedHandCursor);
}

void ImageView::mouseMoveEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    if ((pos - pressPos_).manhattanLength() > kClickTolerancePx) dragged_ = true;
    if (pressButton_ == Qt::RightButton || pressButton_ == Qt::MiddleButton) {
        centre_ -= QPointF(pos - lastPos_) / scale();
        clampCentre();
        update();
        emit viewChanged();
    } else if (pressButton_ == Qt::LeftButton && interaction_ == Interaction::DragHandTarget) {
        if (const auto px = pixelAt(pos)) emit handTargetDragged(*px);
    }
    lastPos_ = pos;
}

void ImageView::mouseReleaseEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    if (event->button() == Qt::LeftButton && pressButton_ == Qt::LeftButton &&
        interaction_ == Interaction::Pick && !dragged_) {
        if (const auto px = pixelAt(pos)) emit pixelClicked(*px);
    }
    pressButton_ = Qt::NoButton;
    unsetCursor();
}

void ImageView::mouseDoubleClickEvent(QMouseEvent* event) {
    // Left double-clicks stay picks (contour points are often set quickly one after another).
    if (event->button() != Qt::LeftButton) {
        resetView();
        return;
    }
    QWidget::mouseDoubleClickEvent(event);
}

void ImageView::wheelEvent(QWheelEvent* event) {
    if (image_.isNull()) return;
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0) return;
    const QPointF cursor = event->position();
    const QPointF underCursor = widgetToImage(cursor);
    zoom_ = std::clamp(zoom_ * std::pow(1.25, steps), kMinZoom, kMaxZoom);
    // Keep the image point under the cursor where it was.
    const QPointF widgetCentre(width() / 2.0, height() / 2.0);
    centre_ = underCursor - (cursor - widgetCentre) / scale();
    clampCentre();
    update();
    emit viewChanged();
    event->accept();
}

}  // namespace vgr::ui
