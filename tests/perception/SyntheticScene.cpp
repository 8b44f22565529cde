#include "tests/perception/SyntheticScene.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <random>

namespace vgr::test {

Eigen::Matrix3d plateRotation(const Plate& plate) {
    const double sx = std::tan(plate.pitchRad), sy = std::tan(plate.rollRad);
    const Eigen::Vector3d z = Eigen::Vector3d(sx, sy, -1.0).normalized();
    const double c = std::cos(plate.yawRad), s = std::sin(plate.yawRad);
    Eigen::Vector3d x(c, s, sx * c + sy * s);
    x = (x - x.dot(z) * z).normalized();
    Eigen::Matrix3d r;
    r.col(0) = x;
    r.col(1) = z.cross(x);
    r.col(2) = z;
    return r;
}

cv::Point2d project(const Intrinsics& k, const Eigen::Vector3d& p) {
    return {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
}

Eigen::Vector3d rayOnPlate(const Intrinsics& k, const Plate& plate, cv::Point2d px) {
    const Eigen::Vector3d d((px.x - k.cx) / k.fx, (px.y - k.cy) / k.fy, 1.0);
    const Eigen::Vector3d n = plateRotation(plate).col(2);
    const double t = n.dot(plate.centreMm) / n.dot(d);
    return t * d;
}

RenderedScene render(const SyntheticScene& scene, std::uint64_t sequence, double timeS) {
    const Intrinsics& k = scene.camera;
    RenderedScene out;
    out.frame.sequence = sequence;
    out.frame.timestampS = timeS;
    out.frame.cloud = cv::Mat(k.height, k.width, CV_32FC3, cv::Scalar::all(0));
    out.frame.left = cv::Mat(k.height, k.width, CV_8UC1, cv::Scalar(128));
    out.plateIndex = cv::Mat(k.height, k.width, CV_32S, cv::Scalar(-1));

    std::vector<Eigen::Matrix3d> rotations;
    for (const auto& p : scene.plates) rotations.push_back(plateRotation(p));
    std::mt19937 rng(scene.seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);

    // Depth buffer: the table, then each plate inside the image box of its corners.
    cv::Mat depth(k.height, k.width, CV_64F,
                  cv::Scalar(scene.tableDepthMm > 0.0 ? scene.tableDepthMm : 0.0));
    for (std::size_t i = 0; i < scene.plates.size(); ++i) {
        const Plate& p = scene.plates[i];
        const Eigen::Matrix3d& r = rotations[i];
        cv::Rect box;
        for (int corner = 0; corner < 4; ++corner) {
            const double sx = (corner & 1) ? 0.5 : -0.5, sy = (corner & 2) ? 0.5 : -0.5;
            const Eigen::Vector3d c =
                p.centreMm + r.col(0) * (sx * p.lengthMm) + r.col(1) * (sy * p.widthMm);
            const cv::Point2d px = project(k, c);
            const cv::Rect one(cvFloor(px.x) - 2, cvFloor(px.y) - 2, 5, 5);
            box = corner == 0 ? one : (box | one);
        }
        box &= cv::Rect(0, 0, k.width, k.height);
        const Eigen::Vector3d n = r.col(2);
        for (int v = box.y; v < box.y + box.height; ++v)
            for (int u = box.x; u < box.x + box.width; ++u) {
                const Eigen::Vector3d d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
                const double denom = n.dot(d);
                if (std::abs(denom) < 1e-9) continue;
                const double t = n.dot(p.centreMm) / denom;
                double& best = depth.at<double>(v, u);
                if (t <= 0.0 || (best > 0.0 && t >= best && out.plateIndex.at<int>(v, u) >= 0) ||
                    (best > 0.0 && out.plateIndex.at<int>(v, u) < 0 && t >= best))
                    continue;
                const Eigen::Vector3d local = r.transpose() * (t * d - p.centreMm);
                const bool inside = p.disc ? local.head<2>().norm() <= p.lengthMm / 2
                                           : std::abs(local.x()) <= p.lengthMm / 2 &&
                                                 std::abs(local.y()) <= p.widthMm / 2;
                if (inside) {
                    best = t;
                    out.plateIndex.at<int>(v, u) = static_cast<int>(i);
                }
            }
    }
    for (int v = 0; v < k.height; ++v) {
        for (int u = 0; u < k.width; ++u) {
            const double best = depth.at<double>(v, u);
            if (!(best > 0.0)) continue;
            const Eigen::Vector3d d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
            double z = best;
            if (scene.depthNoiseMm > 0.0) z += scene.depthNoiseMm * noise(rng);
            if (scene.outlierRate > 0.0 && uniform(rng) < scene.outlierRate)
                z = 300.0 + 2500.0 * uniform(rng);
            const Eigen::Vector3d p = z * d;
            out.frame.cloud.at<cv::Vec3f>(v, u) = cv::Vec3f(
                static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
        }
    }
    for (const auto& h : scene.holes)
        cv::circle(out.frame.cloud, h.centrePx, h.radiusPx, cv::Scalar::all(0), cv::FILLED);
    return out;
}

cv::Point2d visibleCentroid(const RenderedScene& rendered, int index) {
    const cv::Mat mask = rendered.plateIndex == index;
    const cv::Moments m = cv::moments(mask, true);
    return {m.m10 / m.m00, m.m01 / m.m00};
}

}  // namespace vgr::test
