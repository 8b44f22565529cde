#pragma once
// Sampling the organized cloud around a pixel: the paper's 5x5 window averages, the window that
// grows until it holds a valid point, the slant from windows adjacent to the centre window
// (the paper's Figure 6), and a robust plane fit over a set of pixels.

#include "core/common/Status.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <vector>

namespace vgr {

// Which points count: valid (see pointIsValid) and, when `mask` is given, only where mask != 0
// (the band-pass mask, so that a window on the target's edge ignores the table and occluders).
struct SampleFilter {
    double zMaxMm = 2000.0;
    const cv::Mat* mask = nullptr;  // CV_8UC1 of the cloud's size, or null
};

struct WindowSample {
    Eigen::Vector3d meanMm = Eigen::Vector3d::Zero();
    int validPoints = 0;
    int halfSizePx = 0;  // the window is (2h+1)^2, clipped to the image
};

// Mean of the valid points in the (2*halfSize+1)^2 window at `centre`; validPoints = 0 when none.
WindowSample averageWindow(const cv::Mat& cloud, cv::Point2i centre, int halfSize,
                           const SampleFilter& filter);

// The paper's position: the window of `windowSize` (odd) at `centre`, grown by one pixel each
// side until it holds a valid point, at most by `maxGrowthPx`. Fails with the pixel and the
// radius searched when nothing is valid.
Result<WindowSample> growingWindowAverage(const cv::Mat& cloud, cv::Point2i centre, int windowSize,
                                          int maxGrowthPx, const SampleFilter& filter);

struct SlantEstimate {
    double pitchRad = 0.0;                                     // atan(dz/dx)
    double rollRad = 0.0;                                      // atan(dz/dy)
    Eigen::Vector3d normal = Eigen::Vector3d(0.0, 0.0, -1.0);  // toward the camera
    int windowsUsed = 0;
    double residualMm = 0.0;  // RMS misfit of the window means to their plane
};

// The paper's slant: means of the windows left/right (pitch) and above/below (roll) of the centre
// window, each `windowSize` wide and adjacent to it. The slopes come from a least-squares plane
// through the window means, which is exact for a plane even under perspective (the paper's two-
// point trigonometry is not, because the windows' y differ when the surface is tilted in x).
Result<SlantEstimate> windowSlant(const cv::Mat& cloud, cv::Point2i centre, int windowSize,
                                  const SampleFilter& filter);

struct PlaneFitResult {
    Eigen::Vector3d centroidMm = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d(0.0, 0.0, -1.0);  // unit, toward the camera
    double pitchRad = 0.0;
    double rollRad = 0.0;
    double residualMm = 0.0;  // RMS distance of inliers
    int points = 0;           // points offered to the fit
    int inliers = 0;
    double majorSpanMm = 0.0;  // extent of the inliers along their two principal directions
    double minorSpanMm = 0.0;  // (sqrt(12 * variance): a rectangle's side length)
};

struct PlaneFitOptions {
    int maxPoints = 2500;
    int minPoints = 30;
    int iterations = 3;
    double minOutlierThresholdMm = 1.5;
};

// A sample-consensus start (48 deterministic triples), then least-squares planes (smallest
// principal direction of the covariance) with iterative rejection of points farther than
// max(minOutlierThreshold, 3 * 1.4826 * MAD). Buffers are reused.
class PlaneFitter {
  public:
    // Points: the valid cloud points inside `roi` where labels == label (labels CV_32S), or, with
    // label <= 0, every point accepted by `filter` inside `roi`.
    Result<PlaneFitResult> fit(const cv::Mat& cloud, const cv::Rect& roi, const cv::Mat* labels,
                               int label, const SampleFilter& filter,
                               const PlaneFitOptions& options);

  private:
    void consensusPlane(double thresholdMm, Eigen::Vector3d& point, Eigen::Vector3d& normal) const;
    double medianAbsDistance(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);

    std::vector<Eigen::Vector3f> points_;
    std::vector<Eigen::Vector3f> inliers_;
    std::vector<float> distances_;
    std::vector<float> scratch_;
};

// Slopes of a plane with unit normal n: pitch = atan(dz/dx) = atan(-nx/nz), roll = atan(-ny/nz).
void slantFromNormal(const Eigen::Vector3d& normal, double& pitchRad, double& rollRad);

}  // namespace vgr
