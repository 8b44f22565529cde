#include "core/perception/SquareOutline.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>

namespace vgr {

std::optional<SquareOutlineMeasurement> SquareOutline::measure(const cv::Mat& labels,
                                                               const Blob& blob) {
    if (labels.empty() || labels.type() != CV_32SC1) return std::nullopt;
    // One pixel around the box: findContours treats the mask's border as background.
    const cv::Rect roi =
        cv::Rect(blob.bbox.x - 1, blob.bbox.y - 1, blob.bbox.width + 2, blob.bbox.height + 2) &
        cv::Rect(0, 0, labels.cols, labels.rows);
    if (roi.area() <= 0) return std::nullopt;
    cv::compare(labels(roi), cv::Scalar(blob.label), mask_, cv::CMP_EQ);
    contours_.clear();
    cv::findContours(mask_, contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    // A 4-connected blob is one 8-connected outline; the largest, should a pixel stand apart.
    const std::vector<cv::Point>* outline = nullptr;
    double area = 0.0;
    for (const auto& c : contours_) {
        const double a = cv::contourArea(c);
        if (outline == nullptr || a > area) {
            outline = &c;
            area = a;
        }
    }
    if (outline == nullptr || outline->size() < 3) return std::nullopt;
    const cv::RotatedRect rectangle = cv::minAreaRect(*outline);
    if (std::min(rectangle.size.width, rectangle.size.height) < kMinSidePx) return std::nullopt;

    SquareOutlineMeasurement m;
    m.rectangleFill = area / rectangle.size.area();
    // OpenCV's angle range differs between versions; modulo 90 degrees it is the same side.
    double side = std::remainder(rectangle.angle * std::numbers::pi / 180.0, std::numbers::pi / 2);
    if (side <= -std::numbers::pi / 4) side += std::numbers::pi / 2;
    m.sideDirectionRad = side;
    return m;
}

}  // namespace vgr
