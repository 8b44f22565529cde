#include "core/perception/SurfaceSampler.h"

#include "core/perception/CloudPreprocessor.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>

namespace vgr {

namespace {

// The upper median (the value at index n / 2 of the sorted values); reorders `values`. The
// histogram selection this replaced was no faster on a plane fit's 500 to 2,500 distances (under
// a microsecond either way: vgr-bench, rows "plane-fit median").
double medianOf(std::vector<float>& values) {
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

std::string pixelText(cv::Point2i p) {
    return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
}

bool accepted(const cv::Mat& cloud, const SampleFilter& f, int r, int c, cv::Vec3f& p) {
    p = cloud.at<cv::Vec3f>(r, c);
    if (!pointIsValid(p, f.zMaxMm)) return false;
    return f.mask == nullptr || f.mask->at<std::uint8_t>(r, c) != 0;
}

}  // namespace

void slantFromNormal(const Eigen::Vector3d& n, double& pitchRad, double& rollRad) {
    // n points toward the camera, so nz < 0 for any surface the camera can see.
    const double nz = std::min(n.z(), -1e-9);
    pitchRad = std::atan(-n.x() / nz);
    rollRad = std::atan(-n.y() / nz);
}

WindowSample averageWindow(const cv::Mat& cloud, cv::Point2i centre, int halfSize,
                           const SampleFilter& filter) {
    WindowSample s;
    s.halfSizePx = halfSize;
    const int r0 = std::max(centre.y - halfSize, 0),
              r1 = std::min(centre.y + halfSize, cloud.rows - 1);
    const int c0 = std::max(centre.x - halfSize, 0),
              c1 = std::min(centre.x + halfSize, cloud.cols - 1);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    cv::Vec3f p;
    for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c)
            if (accepted(cloud, filter, r, c, p)) {
                sum += Eigen::Vector3d(p[0], p[1], p[2]);
                ++s.validPoints;
            }
    if (s.validPoints > 0) s.meanMm = sum / s.validPoints;
    return s;
}

Result<WindowSample> growingWindowAverage(const cv::Mat& cloud, cv::Point2i centre, int windowSize,
                                          int maxGrowthPx, const SampleFilter& filter) {
    if (cloud.empty() || centre.x < 0 || centre.y < 0 || centre.x >= cloud.cols ||
        centre.y >= cloud.rows)
        return Result<WindowSample>::failure("pixel " + pixelText(centre) + " is outside the " +
                                             std::to_string(cloud.cols) + "x" +
                                             std::to_string(cloud.rows) + " cloud");
    const int h0 = std::max(windowSize, 1) / 2;
    for (int h = h0; h <= h0 + maxGrowthPx; ++h) {
        WindowSample s = averageWindow(cloud, centre, h, filter);
        if (s.validPoints > 0) return s;
    }
    return Result<WindowSample>::failure("no valid depth within " +
                                         std::to_string(h0 + maxGrowthPx) + " px of pixel " +
                                         pixelText(centre));
}

Result<SlantEstimate> windowSlant(const cv::Mat& cloud, cv::Point2i centre, int windowSize,
                                  const SampleFilter& filter) {
    const int w = std::max(windowSize, 1) | 1;
    const int h = w / 2;
    const cv::Point2i offsets[5] = {{0, 0}, {-w, 0}, {w, 0}, {0, -w}, {0, w}};
    Eigen::Matrix<double, 5, 3> a;
    Eigen::Matrix<double, 5, 1> z;
    int rows = 0;
    bool haveX[2] = {false, false}, haveY[2] = {false, false};
    for (int i = 0; i < 5; ++i) {
        const WindowSample s = averageWindow(cloud, centre + offsets[i], h, filter);
        if (s.validPoints == 0) continue;
        a.row(rows) << 1.0, s.meanMm.x(), s.meanMm.y();
        z(rows) = s.meanMm.z();
        ++rows;
        if (i == 1 || i == 2) haveX[i - 1] = true;
        if (i == 3 || i == 4) haveY[i - 3] = true;
    }
    if (!(haveX[0] || haveX[1]) || !(haveY[0] || haveY[1]) || rows < 3)
        return Result<SlantEstimate>::failure(
            "slant at pixel " + pixelText(centre) +
            ": the windows beside the centre window hold no valid depth along " +
            (!(haveX[0] || haveX[1]) ? std::string("x") : std::string("y")));
    const auto A = a.topRows(rows);
    const auto Z = z.topRows(rows);
    const Eigen::Matrix3d ata = A.transpose() * A;
    if (std::abs(ata.determinant()) < 1e-9)
        return Result<SlantEstimate>::failure("slant at pixel " + pixelText(centre) +
                                              ": the window means are collinear");
    const Eigen::Vector3d coef = ata.ldlt().solve(A.transpose() * Z);
    SlantEstimate e;
    e.windowsUsed = rows;
    e.pitchRad = std::atan(coef(1));
    e.rollRad = std::atan(coef(2));
    e.normal = Eigen::Vector3d(coef(1), coef(2), -1.0).normalized();
    e.residualMm = std::sqrt((A * coef - Z).squaredNorm() / rows);
    if (!std::isfinite(e.pitchRad) || !std::isfinite(e.rollRad) || !e.normal.allFinite())
        return Result<SlantEstimate>::failure("slant at pixel " + pixelText(centre) +
                                              " is not finite");
    return e;
}

double PlaneFitter::medianAbsDistance(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
    scratch_.resize(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i)
        scratch_[i] = static_cast<float>(std::abs(normal.dot(points_[i].cast<double>() - point)));
    return medianOf(scratch_);
}

void PlaneFitter::consensusPlane(double thresholdMm, Eigen::Vector3d& point,
                                 Eigen::Vector3d& normal) const {
    // Deterministic: a fixed sequence of triples, scored on an even subset of the points.
    constexpr int kHypotheses = 48;
    constexpr std::size_t kScored = 400;
    const std::size_t n = points_.size();
    const std::size_t step = std::max<std::size_t>(1, n / kScored);
    std::uint32_t state = 0x9e3779b9u;
    auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return static_cast<std::size_t>(state >> 8) % n;
    };
    int bestScore = -1;
    point = points_[n / 2].cast<double>();
    normal = Eigen::Vector3d(0.0, 0.0, -1.0);
    for (int h = 0; h < kHypotheses; ++h) {
        const Eigen::Vector3d a = points_[next()].cast<double>();
        const Eigen::Vector3d b = points_[next()].cast<double>();
        const Eigen::Vector3d c = points_[next()].cast<double>();
        Eigen::Vector3d nrm = (b - a).cross(c - a);
        const double len = nrm.norm();
        if (!(len > 1e-6)) continue;
        nrm /= len;
        int score = 0;
        for (std::size_t i = 0; i < n; i += step)
            score += std::abs(nrm.dot(points_[i].cast<double>() - a)) <= 2.0 * thresholdMm ? 1 : 0;
        if (score > bestScore) {
            bestScore = score;
            point = a;
            normal = nrm;
        }
    }
}

Result<PlaneFitResult> PlaneFitter::fit(const cv::Mat& cloud, const cv::Rect& roiIn,
                                        const cv::Mat* labels, int label,
                                        const SampleFilter& filter,
                                        const PlaneFitOptions& options) {
    const cv::Rect roi = roiIn & cv::Rect(0, 0, cloud.cols, cloud.rows);
    if (roi.area() <= 0) return Result<PlaneFitResult>::failure("plane fit: empty region");
    const int maxPoints = std::max(options.maxPoints, 3);
    const int stride =
        std::max(1, static_cast<int>(std::sqrt(static_cast<double>(roi.area()) / maxPoints)));
    points_.clear();
    for (int r = roi.y; r < roi.y + roi.height; r += stride) {
        const cv::Vec3f* row = cloud.ptr<cv::Vec3f>(r);
        const int* lab = labels != nullptr && label > 0 ? labels->ptr<int>(r) : nullptr;
        const std::uint8_t* m =
            filter.mask != nullptr ? filter.mask->ptr<std::uint8_t>(r) : nullptr;
        for (int c = roi.x; c < roi.x + roi.width; c += stride) {
            if (lab != nullptr && lab[c] != label) continue;
            if (m != nullptr && m[c] == 0) continue;
            if (!pointIsValid(row[c], filter.zMaxMm)) continue;
            points_.emplace_back(row[c][0], row[c][1], row[c][2]);
        }
    }
    PlaneFitResult res;
    res.points = static_cast<int>(points_.size());
    if (res.points < std::max(options.minPoints, 3))
        return Result<PlaneFitResult>::failure(
            "plane fit: only " + std::to_string(res.points) + " valid points (need " +
            std::to_string(std::max(options.minPoints, 3)) + ")");

    // Start from a sample-consensus plane, so that gross outliers (false matches, a neighbour's
    // edge) cannot tilt the first least-squares fit; then alternate robust rejection and refits.
    Eigen::Vector3d mean, normal;
    Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
    consensusPlane(options.minOutlierThresholdMm, mean, normal);
    std::size_t lastInliers = 0;
    for (int it = 0; it <= std::max(options.iterations, 0); ++it) {
        distances_.resize(points_.size());
        for (std::size_t i = 0; i < points_.size(); ++i)
            distances_[i] =
                static_cast<float>(std::abs(normal.dot(points_[i].cast<double>() - mean)));
        scratch_.assign(distances_.begin(), distances_.end());  // distances_ is read again below
        const double median = medianOf(scratch_);
        const double threshold = std::max(options.minOutlierThresholdMm, 3.0 * 1.4826 * median);
        inliers_.clear();
        for (std::size_t i = 0; i < points_.size(); ++i)
            if (distances_[i] <= threshold) inliers_.push_back(points_[i]);
        if (static_cast<int>(inliers_.size()) < std::max(options.minPoints, 3))
            break;  // keep the last
        if (it > 0 && inliers_.size() == lastInliers) break;
        lastInliers = inliers_.size();
        Eigen::Vector3d m = Eigen::Vector3d::Zero();
        for (const auto& p : inliers_) m += p.cast<double>();
        m /= static_cast<double>(inliers_.size());
        // The six distinct sums in locals: accumulated into a matrix in memory, each point's
        // outer product waited on the previous one's stores. Same products, same order.
        double c00 = 0.0, c01 = 0.0, c02 = 0.0, c11 = 0.0, c12 = 0.0, c22 = 0.0;
        for (const auto& p : inliers_) {
            const Eigen::Vector3d d = p.cast<double>() - m;
            c00 += d.x() * d.x();
            c01 += d.x() * d.y();
            c02 += d.x() * d.z();
            c11 += d.y() * d.y();
            c12 += d.y() * d.z();
            c22 += d.z() * d.z();
        }
        Eigen::Matrix3d cov;
        cov << c00, c01, c02, c01, c11, c12, c02, c12, c22;
        cov /= static_cast<double>(inliers_.size());
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
        mean = m;
        normal = eig.eigenvectors().col(0);  // ascending eigenvalues: smallest first
        eigenvalues = eig.eigenvalues();
    }
    // The final inliers of the final plane.
    const double finalThreshold =
        std::max(options.minOutlierThresholdMm, 3.0 * 1.4826 * medianAbsDistance(mean, normal));
    inliers_.clear();
    for (const auto& p : points_)
        if (std::abs(normal.dot(p.cast<double>() - mean)) <= finalThreshold) inliers_.push_back(p);
    if (normal.dot(mean) > 0.0) normal = -normal;  // toward the camera at the origin

    double sq = 0.0;
    for (const auto& p : inliers_) {
        const double d = normal.dot(p.cast<double>() - mean);
        sq += d * d;
    }
    res.centroidMm = mean;
    res.normal = normal;
    res.inliers = static_cast<int>(inliers_.size());
    res.residualMm = std::sqrt(sq / std::max<std::size_t>(inliers_.size(), 1));
    res.majorSpanMm = std::sqrt(12.0 * std::max(eigenvalues(2), 0.0));
    res.minorSpanMm = std::sqrt(12.0 * std::max(eigenvalues(1), 0.0));
    slantFromNormal(normal, res.pitchRad, res.rollRad);
    if (!normal.allFinite() || !mean.allFinite() || !std::isfinite(res.residualMm))
        return Result<PlaneFitResult>::failure("plane fit: not finite");
    if (normal.z() > -0.05)
        return Result<PlaneFitResult>::failure(
            "plane fit: the surface is seen edge-on (normal " + std::to_string(normal.x()) + ", " +
            std::to_string(normal.y()) + ", " + std::to_string(normal.z()) + ")");
    return res;
}

}  // namespace vgr
