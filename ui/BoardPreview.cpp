#include "ui/BoardPreview.h"

#include "ui/ImageOverlay.h"

#include <QPainter>

namespace vgr::ui {

QImage boardPreview(const cv::Mat& grey, const calib::BoardDetection& detection) {
    QImage image = frameImageToQImage(grey).convertToFormat(QImage::Format_RGB32);
    if (!detection.found()) return image;
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(255, 170, 0), 1.0));
    for (std::size_t i = 1; i < detection.corners.size(); ++i)
        p.drawLine(QPointF(detection.corners[i - 1].x, detection.corners[i - 1].y),
                   QPointF(detection.corners[i].x, detection.corners[i].y));
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(40, 220, 90));
    for (const auto& c : detection.corners) p.drawEllipse(QPointF(c.x, c.y), 2.5, 2.5);
    return image;
}

}  // namespace vgr::ui
