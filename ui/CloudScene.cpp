#include "ui/CloudScene.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vgr::ui {
namespace {

bool isMeasured(const cv::Vec3f& p) {
    return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) && p[2] > 0.0f;
}

}  // namespace

std::optional<Eigen::Vector3d> cloudPointNear(const cv::Mat& cloud, cv::Point pixel,
                                              int searchRadiusPx) {
    if (cloud.empty() || cloud.type() != CV_32FC3) return std::nullopt;
    std::optional<Eigen::Vector3d> best;
    int bestDistance = std::numeric_limits<int>::max();
    for (int dy = -searchRadiusPx; dy <= searchRadiusPx; ++dy) {
        const int y = pixel.y + dy;
        if (y < 0 || y >= cloud.rows) continue;
        for (int dx = -searchRadiusPx; dx <= searchRadiusPx; ++dx) {
            const int x = pixel.x + dx;
            if (x < 0 || x >= cloud.cols) continue;
            const int d = dx * dx + dy * dy;
            if (d >= bestDistance) continue;
            const cv::Vec3f& p = cloud.at<cv::Vec3f>(y, x);
            if (!isMeasured(p)) continue;
            bestDistance = d;
            best = Eigen::Vector3d(p[0], p[1], p[2]);
        }
    }
    return best;
}

std::vector<Eigen::Vector3d> contourPathOnCloud(const cv::Mat& cloud, cv::Point start,
                                                cv::Point end, int samples) {
    std::vector<Eigen::Vector3d> path;
    samples = std::max(samples, 2);
    for (int i = 0; i < samples; ++i) {
        const double t = double(i) / (samples - 1);
        const cv::Point px(static_cast<int>(std::lround(start.x + t * (end.x - start.x))),
                           static_cast<int>(std::lround(start.y + t * (end.y - start.y))));
        if (auto p = cloudPointNear(cloud, px, 2)) path.push_back(*p);
    }
    return path;
}

}  // namespace vgr::ui
