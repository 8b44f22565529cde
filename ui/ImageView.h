#pragma once
// The live left image with its overlays: crosshair at the image centre (where the robot must
// keep the target), red border around the identified target, and toggleable layers (band-pass
// mask, candidate blobs, prediction, measured axes). Wheel zooms about the cursor, right or
// middle drag pans, a right or middle double-click fits. A left click is delivered as an image
// pixel.

#include "ui/ImageOverlay.h"

#include <QColor>
#include <QImage>
#include <QPoint>
#include <QWidget>

namespace vgr::ui {

class ImageView : public QWidget {
    Q_OBJECT
  public:
    enum class Interaction { Pick, DragHandTarget };

    explicit ImageView(QWidget* parent = nullptr);

    void setImage(const QImage& image);
    const QImage& image() const { return image_; }
    void setOverlay(ImageOverlay overlay);
    const ImageOverlay& overlay() const { return overlay_; }
    void setLayers(const OverlayLayers& layers);
    const OverlayLayers& layers() const { return layers_; }
    // A one-line state banner drawn over the top-left corner; empty text hides it.
    void setBanner(const QString& text, const QColor& background);
    const QString& bannerText() const { return bannerText_; }
    void setInteraction(Interaction interaction) { interaction_ = interaction; }
    Interaction interaction() const { return interaction_; }

    // zoom 1 fits the whole image; `imageCentre` is the image point shown at the widget centre.
    void setView(double zoom, QPointF imageCentre);
    void resetView();
    double zoom() const { return zoom_; }
    QPointF viewCentre() const { return centre_; }

    QPointF widgetToImage(QPointF widgetPos) const;
    QPointF imageToWidget(QPointF imagePos) const;
    // The image pixel under a widget pixel, or nullopt outside the image.
    std::optional<QPoint> pixelAt(QPoint widgetPos) const;

    QSize sizeHint() const override { return {800, 600}; }
    QSize minimumSizeHint() const override { return {320, 240}; }

  signals:
    void pixelClicked(QPoint imagePixel);
    void handTargetDragged(QPoint imagePixel);
    void viewChanged();

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

  private:
    double scale() const;
    QPointF offset() const;
    void clampCentre();
    void drawOverlay(class QPainter& painter) const;
    void drawCrosshair(QPainter& painter) const;
    void drawBlobs(QPainter& painter) const;
    void drawContour(QPainter& painter) const;
    void drawLabel(QPainter& painter, QPointF at, const QString& text, const QColor& color) const;

    QImage image_;
    QImage tintedMask_;  // the band-pass mask as a translucent colour layer, built once per mask
    ImageOverlay overlay_;
    OverlayLayers layers_;
    QString bannerText_;
    QColor bannerColor_;
    Interaction interaction_ = Interaction::Pick;
    double zoom_ = 1.0;
    QPointF centre_{0.0, 0.0};
    QPoint pressPos_;
    QPoint lastPos_;
    Qt::MouseButton pressButton_ = Qt::NoButton;
    bool dragged_ = false;
};

}  // namespace vgr::ui
