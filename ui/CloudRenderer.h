#pragma once
// Renders a CloudScene with VTK into an off-screen window and hands back the pixels as a
// QImage. Debian's VTK Qt module is built for Qt5, so this is the bridge into a Qt6 widget:
// slower than a shared GL context, but it renders correctly on Mesa. GUI thread only.

#include "ui/CloudScene.h"

#include <QImage>
#include <QPointF>
#include <QSize>

#include <memory>
#include <optional>

namespace vgr::ui {

class CloudRenderer {
  public:
    // Clouds larger than this are subsampled on a regular grid for display.
    static constexpr int kMaxDisplayedPoints = 60000;
    // The grid pitch (1 = every point) used for a cloud with this many measured points.
    static int displayStride(double measuredPoints);

    CloudRenderer();
    ~CloudRenderer();
    CloudRenderer(const CloudRenderer&) = delete;
    CloudRenderer& operator=(const CloudRenderer&) = delete;

    void setScene(const CloudScene& scene);
    void setSize(QSize size);
    QSize size() const;

    // Looks from behind the camera at the whole current cloud, camera up = image up. The
    // renderer does this by itself on the first cloud, and on the first cloud of a camera with
    // other intrinsics; rotate, zoom and pan are kept across new frames otherwise.
    void resetView();
    // Frames the next cloud that has points (another cell was connected).
    void frameNextCloud();
    void rotate(double azimuthDeg, double elevationDeg);
    void zoom(double factor);                    // > 1 moves closer
    void pan(double dxPixels, double dyPixels);  // the scene follows the mouse

    QImage render();
    int displayedPointCount() const;
    int displayedTargetPointCount() const;
    // Where a point of the camera frame lands in the last rendered image (top-left origin).
    std::optional<QPointF> project(const Eigen::Vector3d& pointMm) const;
    static QColor backgroundColor();

  private:
    struct Pipeline;
    std::unique_ptr<Pipeline> p_;
};

}  // namespace vgr::ui
