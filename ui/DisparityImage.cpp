#include "ui/DisparityImage.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace vgr::ui {

namespace {

constexpr int kColourMap = cv::COLORMAP_TURBO;

QImage fromBgr(const cv::Mat& bgr) {
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<qsizetype>(rgb.step),
                  QImage::Format_RGB888)
        .copy();
}

}  // namespace

QImage colouredDisparity(const cv::Mat& disparityPx, int minDisparity, int maxDisparity) {
    if (disparityPx.empty() || disparityPx.type() != CV_32F) return {};
    // Turbo runs from blue (0) to red (255): the far end of the range blue, the near red.
    const double span = std::max(1, maxDisparity - minDisparity);
    cv::Mat scaled;
    disparityPx.convertTo(scaled, CV_8U, 255.0 / span, -255.0 * minDisparity / span);
    cv::Mat coloured;
    cv::applyColorMap(scaled, coloured, kColourMap);
    coloured.setTo(cv::Scalar::all(0), disparityPx <= 0.0f);
    return fromBgr(coloured);
}

QImage disparityScale(int width, int height) {
    if (width <= 0 || height <= 0) return {};
    cv::Mat ramp(height, 1, CV_8U);
    for (int y = 0; y < height; ++y)
        ramp.at<std::uint8_t>(y) =
            static_cast<std::uint8_t>(255 - (255 * y) / std::max(1, height - 1));
    cv::Mat coloured;
    cv::applyColorMap(ramp, coloured, kColourMap);
    cv::Mat wide;
    cv::repeat(coloured, 1, width, wide);
    return fromBgr(wide);
}

QImage greyImage(const cv::Mat& image) {
    if (image.empty() || image.type() != CV_8UC1) return {};
    return QImage(image.data, image.cols, image.rows, static_cast<qsizetype>(image.step),
                  QImage::Format_Grayscale8)
        .copy();
}

double matchedShare(const cv::Mat& disparityPx, const cv::Rect& region) {
    if (disparityPx.empty()) return 0.0;
    const cv::Rect whole(0, 0, disparityPx.cols, disparityPx.rows);
    const cv::Rect r = region.empty() ? whole : (region & whole);
    if (r.empty()) return 0.0;
    const cv::Mat inside = disparityPx(r);
    return static_cast<double>(cv::countNonZero(inside > 0.0f)) / static_cast<double>(r.area());
}

}  // namespace vgr::ui
