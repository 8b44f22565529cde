#include "ui/BoardPreview.h"

#include "core/calibration/HandEyeCalibrator.h"
#include "ui/ImageOverlay.h"

#include <QPainter>

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>

namespace vgr::ui {

std::optional<BoardAxesPx> boardAxesInImage(const calib::CalibrationBoard& board,
                                            const calib::BoardDetection& detection,
                                            const cv::Mat& cameraMatrix,
                                            const cv::Mat& distortion) {
    if (!detection.found() || cameraMatrix.empty()) return std::nullopt;
    const auto pose = calib::boardPoseFromCorners(board, detection.corners, detection.ids,
                                                  cameraMatrix, distortion);
    if (!pose) return std::nullopt;
    const Pose& p = pose.value();
    const double length = 3.0 * board.squareMm;
    const cv::Point3f o = board.cornerPoint(0);
    const std::vector<cv::Point3d> ends{
        {o.x, o.y, o.z},
        {o.x + length, o.y, o.z},
        {o.x, o.y + length, o.z},
        // The board's z points away from the camera; drawn towards it, the axis reads as the
        // board's normal sticking out of it.
        {o.x, o.y, o.z - length}};
    std::vector<cv::Point2d> px;
    for (const auto& e : ends) {
        const Eigen::Vector3d inCamera = p * Eigen::Vector3d(e.x, e.y, e.z);
        if (inCamera.z() <= 1.0) return std::nullopt;
    }
    cv::Mat rvec, tvec(3, 1, CV_64F);
    cv::Mat r(3, 3, CV_64F);
    for (int i = 0; i < 3; ++i) {
        tvec.at<double>(i) = p.translation()[i];
        for (int j = 0; j < 3; ++j) r.at<double>(i, j) = p.linear()(i, j);
    }
    cv::Rodrigues(r, rvec);
    cv::projectPoints(ends, rvec, tvec, cameraMatrix, distortion, px);
    auto q = [&px](std::size_t i) { return QPointF(px[i].x, px[i].y); };
    return BoardAxesPx{q(0), q(1), q(2), q(3)};
}

QImage boardPreview(const cv::Mat& grey, const calib::BoardDetection& detection,
                    const std::optional<BoardAxesPx>& axes) {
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
    // Sized with the image, so that the dots still show when a dialog shows it scaled down.
    const double radius = std::max(2.5, image.width() / 200.0);
    for (const auto& c : detection.corners) p.drawEllipse(QPointF(c.x, c.y), radius, radius);
    const QPointF first(detection.corners.front().x, detection.corners.front().y);
    p.drawEllipse(first, 1.8 * radius, 1.8 * radius);
    if (!axes) return image;
    const double width = std::max(2.0, image.width() / 200.0);
    struct Line {
        QPointF end;
        QColor colour;
        const char* name;
    };
    const Line lines[3] = {{axes->x, QColor(235, 50, 50), "x"},
                           {axes->y, QColor(40, 220, 90), "y"},
                           {axes->z, QColor(60, 120, 255), "z"}};
    QFont font = p.font();
    font.setPixelSize(std::max(10, image.height() / 32));
    font.setBold(true);
    p.setFont(font);
    for (const Line& l : lines) {
        p.setPen(QPen(l.colour, width, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(axes->origin, l.end);
        // The name just beyond the axis' end, along it.
        const QPointF along = l.end - axes->origin;
        const double n = std::hypot(along.x(), along.y());
        const QPointF at = n > 1e-6 ? l.end + along * (10.0 / n) : l.end;
        p.drawText(QRectF(at.x() - 10, at.y() - 10, 20, 20), Qt::AlignCenter, l.name);
    }
    return image;
}

}  // namespace vgr::ui
