#pragma once
// The paper's measurement of a surface: position from the 5x5 window that grows until it holds a
// valid point, and slant (pitch, roll) from the windows beside it or from a robust plane fit.
// Used on a target blob by the tracker, and at a bare pixel by contour following.

#include "core/common/Status.h"
#include "core/perception/BlobAnalyzer.h"
#include "core/perception/PerceptionConfig.h"
#include "core/perception/SurfaceSampler.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <string>

namespace vgr {

struct SurfaceMeasurement {
    cv::Point2i pixel;
    Eigen::Vector3d positionMm = Eigen::Vector3d::Zero();  // window mean at `pixel`
    int windowPoints = 0;
    int windowGrowthPx = 0;  // beyond the configured window, each side

    OrientationMethod method = OrientationMethod::PlaneFit;
    bool slantValid = false;   // pitch, roll and normal measured by `method`
    std::string slantProblem;  // why not, when not
    double pitchRad = 0.0;     // atan(dz/dx)
    double rollRad = 0.0;      // atan(dz/dy)
    Eigen::Vector3d normal = Eigen::Vector3d(0.0, 0.0, -1.0);  // toward the camera

    // The plane fit, always attempted: its quality describes the surface whichever method gave
    // the slant.
    bool planeValid = false;
    double planeResidualMm = 0.0;
    int planePoints = 0;
    int planeInliers = 0;
    double majorSpanMm = 0.0;
    double minorSpanMm = 0.0;
};

class SurfaceMeasurer {
  public:
    // At a bare pixel: the position window, and the slant over a square patch of
    // (2 * patchHalfPx + 1)^2 pixels (plane fit) or the paper's adjacent windows. Fails with the
    // reason when the pixel is outside the cloud or no depth is near it.
    Result<SurfaceMeasurement> atPixel(const cv::Mat& cloud, cv::Point2i pixel,
                                       const PerceptionConfig& config, int patchHalfPx);

    // On a blob of the band-pass mask: the window at the blob's centroid over in-band points,
    // the plane over the blob's points.
    Result<SurfaceMeasurement> onBlob(const cv::Mat& cloud, const cv::Mat& bandMask,
                                      const cv::Mat& labels, const Blob& blob,
                                      const PerceptionConfig& config);

  private:
    void slantByMethod(const cv::Mat& cloud, const SampleFilter& filter,
                       const PerceptionConfig& config, const Result<PlaneFitResult>& plane,
                       SurfaceMeasurement& m);
    PlaneFitter planeFitter_;
};

PlaneFitOptions planeFitOptions(const PerceptionConfig& config);

}  // namespace vgr
