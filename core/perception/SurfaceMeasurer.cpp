#include "core/perception/SurfaceMeasurer.h"

#include <cmath>

namespace vgr {

PlaneFitOptions planeFitOptions(const PerceptionConfig& config) {
    PlaneFitOptions o;
    o.maxPoints = config.planeFit.maxPoints;
    o.minPoints = config.planeFit.minPoints;
    o.iterations = config.planeFit.iterations;
    o.minOutlierThresholdMm = config.planeFit.minOutlierThresholdMm;
    return o;
}

namespace {

void copyPlane(const Result<PlaneFitResult>& plane, SurfaceMeasurement& m) {
    if (!plane) return;
    m.planeValid = true;
    m.planeResidualMm = plane->residualMm;
    m.planePoints = plane->points;
    m.planeInliers = plane->inliers;
    m.majorSpanMm = plane->majorSpanMm;
    m.minorSpanMm = plane->minorSpanMm;
}

}  // namespace

void SurfaceMeasurer::slantByMethod(const cv::Mat& cloud, const SampleFilter& filter,
                                    const PerceptionConfig& config,
                                    const Result<PlaneFitResult>& plane, SurfaceMeasurement& m) {
    m.method = config.orientation;
    if (config.orientation == OrientationMethod::PlaneFit) {
        if (!plane) {
            m.slantProblem = plane.error();
            return;
        }
        m.slantValid = true;
        m.pitchRad = plane->pitchRad;
        m.rollRad = plane->rollRad;
        m.normal = plane->normal;
    } else {
        const auto slant = windowSlant(cloud, m.pixel, config.windowSizePx, filter);
        if (!slant) {
            m.slantProblem = slant.error();
            return;
        }
        m.slantValid = true;
        m.pitchRad = slant->pitchRad;
        m.rollRad = slant->rollRad;
        m.normal = slant->normal;
    }
}

Result<SurfaceMeasurement> SurfaceMeasurer::atPixel(const cv::Mat& cloud, cv::Point2i pixel,
                                                    const PerceptionConfig& config,
                                                    int patchHalfPx) {
    const SampleFilter filter{config.zMaxMm, nullptr};
    const auto window =
        growingWindowAverage(cloud, pixel, config.windowSizePx, config.maxWindowGrowthPx, filter);
    if (!window) return Result<SurfaceMeasurement>::failure(window.error());
    SurfaceMeasurement m;
    m.pixel = pixel;
    m.positionMm = window->meanMm;
    m.windowPoints = window->validPoints;
    m.windowGrowthPx = window->halfSizePx - config.windowSizePx / 2;

    const cv::Rect patch(pixel.x - patchHalfPx, pixel.y - patchHalfPx, 2 * patchHalfPx + 1,
                         2 * patchHalfPx + 1);
    const auto plane = planeFitter_.fit(cloud, patch, nullptr, 0, filter, planeFitOptions(config));
    copyPlane(plane, m);
    slantByMethod(cloud, filter, config, plane, m);
    return m;
}

Result<SurfaceMeasurement> SurfaceMeasurer::onBlob(const cv::Mat& cloud, const cv::Mat& bandMask,
                                                   const cv::Mat& labels, const Blob& blob,
                                                   const PerceptionConfig& config) {
    const SampleFilter filter{config.zMaxMm, &bandMask};
    SurfaceMeasurement m;
    m.pixel = cv::Point2i(static_cast<int>(std::lround(blob.centroidPx.x)),
                          static_cast<int>(std::lround(blob.centroidPx.y)));
    const auto plane =
        planeFitter_.fit(cloud, blob.bbox, &labels, blob.label, filter, planeFitOptions(config));
    copyPlane(plane, m);
    const auto window =
        growingWindowAverage(cloud, m.pixel, config.windowSizePx, config.maxWindowGrowthPx, filter);
    if (window) {
        m.positionMm = window->meanMm;
        m.windowPoints = window->validPoints;
        m.windowGrowthPx = window->halfSizePx - config.windowSizePx / 2;
        // The depth of a flat target from its plane, along the window's ray: the window's 25
        // points share one disparity error (a matcher's pixel locking steps 4 mm at 600 mm on a
        // fronto-parallel plate), the plane averages the blob's thousands. A curved surface
        // (residual above the trusted one) keeps the window's depth.
        if (plane && plane->residualMm <= config.planeFit.maxTrustedResidualMm) {
            const double along = plane->normal.dot(m.positionMm);
            if (std::abs(along) > 1e-6 * m.positionMm.norm())
                m.positionMm *= plane->normal.dot(plane->centroidMm) / along;
        }
    } else if (plane) {
        // The centroid of a ring or a crescent can lie off the blob: the fitted plane's centre of
        // the blob's points stands in for the window.
        m.positionMm = plane->centroidMm;
        m.windowGrowthPx = -1;
    } else {
        return Result<SurfaceMeasurement>::failure("blob " + std::to_string(blob.id) + ": " +
                                                   window.error() + ", and " + plane.error());
    }
    slantByMethod(cloud, filter, config, plane, m);
    return m;
}

}  // namespace vgr
