#include "core/calibration/SampleCoverage.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vgr::calib {

namespace {

double angleAt(const cv::Point2f& a, const cv::Point2f& b, const cv::Point2f& c) {
    const cv::Point2f ab = a - b, cb = c - b;
    return std::acos(std::clamp(ab.dot(cb) / (cv::norm(ab) * cv::norm(cb)), -1.0, 1.0));
}

}  // namespace

std::optional<ViewParameters> viewParameters(const CalibrationBoard& board, const BoardDetection& d,
                                             const cv::Size& image) {
    if (d.corners.size() < 4 || d.corners.size() != d.ids.size() || image.area() <= 0)
        return std::nullopt;
    // The four outermost corners seen, by their place on the board (which also works for a
    // partly seen ChArUco board): extremes of row + column and of column - row.
    const int perRow = board.kind == BoardKind::Chessboard ? board.cols : board.cols - 1;
    std::size_t topLeft = 0, topRight = 0, bottomRight = 0, bottomLeft = 0;
    auto rc = [&](std::size_t i) { return std::pair{d.ids[i] / perRow, d.ids[i] % perRow}; };
    for (std::size_t i = 1; i < d.ids.size(); ++i) {
        const auto [r, c] = rc(i);
        if (r + c < rc(topLeft).first + rc(topLeft).second) topLeft = i;
        if (r + c > rc(bottomRight).first + rc(bottomRight).second) bottomRight = i;
        if (c - r > rc(topRight).second - rc(topRight).first) topRight = i;
        if (r - c > rc(bottomLeft).first - rc(bottomLeft).second) bottomLeft = i;
    }
    const std::vector<cv::Point2f> quad{d.corners[topLeft], d.corners[topRight],
                                        d.corners[bottomRight], d.corners[bottomLeft]};
    const double area = cv::contourArea(quad);
    if (area <= 0.0) return std::nullopt;

    ViewParameters p;
    // Position of the corners' mean within the room the board leaves (as ROS does).
    cv::Point2f mean(0, 0);
    float minX = 1e9f, maxX = -1e9f, minY = 1e9f, maxY = -1e9f;
    for (const auto& c : d.corners) {
        mean += c;
        minX = std::min(minX, c.x);
        maxX = std::max(maxX, c.x);
        minY = std::min(minY, c.y);
        maxY = std::max(maxY, c.y);
    }
    mean *= 1.0f / static_cast<float>(d.corners.size());
    const double borderX = std::max(1.0f, image.width - (maxX - minX));
    const double borderY = std::max(1.0f, image.height - (maxY - minY));
    p.x = std::clamp((mean.x - 0.5 * (maxX - minX)) / borderX, 0.0, 1.0);
    p.y = std::clamp((mean.y - 0.5 * (maxY - minY)) / borderY, 0.0, 1.0);
    p.size = std::sqrt(area / image.area());
    // Skew: how far the board's top-right corner is from a right angle, scaled to 0..1.
    const double angle = angleAt(quad[0], quad[1], quad[2]);
    p.skew = std::min(1.0, 2.0 * std::abs(0.5 * CV_PI - angle));
    return p;
}

bool SampleCoverage::offer(const ViewParameters& v) {
    for (const auto& k : kept_) {
        const double distance = std::abs(v.x - k.x) + std::abs(v.y - k.y) +
                                std::abs(v.size - k.size) + std::abs(v.skew - k.skew);
        if (distance < settings_.minimumDistance) return false;
    }
    kept_.push_back(v);
    return true;
}

void SampleCoverage::remove(std::size_t index) {
    if (index < kept_.size()) kept_.erase(kept_.begin() + static_cast<std::ptrdiff_t>(index));
}

std::array<double, 4> SampleCoverage::progress() const {
    std::array<double, 4> out{};
    if (kept_.empty()) return out;
    const auto span = [&](auto member) {
        double lo = 1e9, hi = -1e9;
        for (const auto& k : kept_) {
            lo = std::min(lo, k.*member);
            hi = std::max(hi, k.*member);
        }
        return hi - lo;
    };
    const std::array<double, 4> ranges{span(&ViewParameters::x), span(&ViewParameters::y),
                                       span(&ViewParameters::size), span(&ViewParameters::skew)};
    for (int i = 0; i < 4; ++i)
        out[static_cast<std::size_t>(i)] =
            std::min(1.0, ranges[static_cast<std::size_t>(i)] /
                              settings_.wantedRange[static_cast<std::size_t>(i)]);
    return out;
}

bool SampleCoverage::readyToCalibrate() const {
    if (static_cast<int>(kept_.size()) >= settings_.enoughSamples) return true;
    const auto p = progress();
    return kept_.size() >= 4 && std::all_of(p.begin(), p.end(), [](double v) { return v >= 1.0; });
}

}  // namespace vgr::calib
