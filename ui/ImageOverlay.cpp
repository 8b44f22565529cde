#include "ui/ImageOverlay.h"

#include <opencv2/imgproc.hpp>

namespace vgr::ui {

QImage maskToImage(const cv::Mat& mask) {
    if (mask.empty() || mask.type() != CV_8UC1) return {};
    QImage view(mask.data, mask.cols, mask.rows, static_cast<qsizetype>(mask.step),
                QImage::Format_Grayscale8);
    return view.copy();
}

QImage frameImageToQImage(const cv::Mat& image) {
    if (image.empty()) return {};
    if (image.type() == CV_8UC1) return maskToImage(image);
    if (image.type() == CV_8UC3) {
        cv::Mat rgb;
        cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
        QImage view(rgb.data, rgb.cols, rgb.rows, static_cast<qsizetype>(rgb.step),
                    QImage::Format_RGB888);
        return view.copy();
    }
    return {};
}

}  // namespace vgr::ui
