#include "core/runtime/TrackingStage.h"

#include <chrono>
#include <cmath>

namespace vgr {

TrackingStage::TrackingStage(const PerceptionConfig& config, const PoseHistory& cameraPoses)
    : tracker_(config), cameraPoses_(cameraPoses) {}

void TrackingStage::requestSelect(cv::Point2i pixel) {
    std::lock_guard lock(requestMutex_);
    request_ = Request::Select;
    selectPixel_ = pixel;
}

void TrackingStage::requestContour(const ContourPoints& points) {
    std::lock_guard lock(requestMutex_);
    request_ = Request::Contour;
    contourPoints_ = points;
}

void TrackingStage::requestForget() {
    std::lock_guard lock(requestMutex_);
    request_ = Request::Forget;
}

TrackingResult TrackingStage::process(const Frame& frame) {
    Request request;
    cv::Point2i pixel;
    ContourPoints points;
    {
        std::lock_guard lock(requestMutex_);
        request = request_;
        request_ = Request::None;
        pixel = selectPixel_;
        points = contourPoints_;
    }
    const auto started = std::chrono::steady_clock::now();
    const std::optional<Pose> cameraInBase = cameraPoses_.at(frame.timestampS);
    TrackingResult result;
    TargetObservation obs;

    switch (request) {
        case Request::Select:
            obs = tracker_.select(frame, pixel);
            mode_ = tracker_.hasTarget() ? Mode::Target : Mode::Idle;
            if (!tracker_.hasTarget()) result.problem = obs.reason;
            break;
        case Request::Contour:
            tracker_.reset();
            result = resolveContour(frame, points, cameraInBase);
            result.contourRequest = points;
            mode_ = result.contourPath ? Mode::Surface : Mode::Idle;
            contourPath_ = result.contourPath;
            break;
        case Request::Forget:
            tracker_.reset();
            mode_ = Mode::Idle;
            break;
        case Request::None:
            break;
    }

    if (request != Request::Select) {
        if (mode_ == Mode::Target) {
            // The tracker's filter works in the camera frame; tell it how the camera moved.
            if (cameraInBase && previousCameraInBase_)
                obs = tracker_.update(frame, previousCameraInBase_->inverse() * *cameraInBase);
            else
                obs = tracker_.update(frame);
        } else if (mode_ == Mode::Surface) {
            obs = surfaceObservation(frame, cameraInBase);
        } else {
            obs.frameSequence = frame.sequence;
            obs.timestampS = frame.timestampS;
            obs.status = TargetStatus::NoTarget;
            obs.reason = "no target selected";
        }
    }
    previousCameraInBase_ = cameraInBase;
    const bool perceived = request == Request::Select || request == Request::Contour ||
                           mode_ == Mode::Target || mode_ == Mode::Surface;
    if (perceived)
        result.perceptionMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
                .count();
    result.observation = std::make_shared<const TargetObservation>(std::move(obs));
    return result;
}

TrackingResult TrackingStage::resolveContour(const Frame& frame, const ContourPoints& points,
                                             const std::optional<Pose>& cameraInBase) {
    TrackingResult result;
    if (!points.hasEnd) {
        result.problem = "contour: pick the end point too";
        return result;
    }
    if (!cameraInBase) {
        result.problem = "contour: the camera pose at this frame is unknown (no robot state yet)";
        return result;
    }
    auto start = tracker_.measureAtPixel(frame, points.startPx);
    auto end = tracker_.measureAtPixel(frame, points.endPx);
    if (!start || !end) {
        result.problem =
            "contour: " + (!start ? "start point: " + start.error() : "end point: " + end.error());
        return result;
    }
    ContourPath path;
    path.pixels = points;
    path.startMm = *cameraInBase * start->positionMm;
    path.endMm = *cameraInBase * end->positionMm;
    // The measured normal points toward the camera; in the base frame that is away from the
    // surface, which is what the approach needs.
    path.startNormal = (cameraInBase->linear() * start->normal).normalized();
    if ((path.endMm - path.startMm).head<2>().norm() < 5.0) {
        result.problem = "contour: start and end are less than 5 mm apart";
        return result;
    }
    result.contourPath = path;
    return result;
}

TargetObservation TrackingStage::surfaceObservation(const Frame& frame,
                                                    const std::optional<Pose>& cameraInBase) {
    TargetObservation obs;
    obs.frameSequence = frame.sequence;
    obs.timestampS = frame.timestampS;
    const cv::Point2i centre(frame.cloud.cols / 2, frame.cloud.rows / 2);
    auto m = tracker_.measureAtPixel(frame, centre);
    if (!m) {
        obs.status = TargetStatus::Lost;
        obs.reason = "no depth under the image centre: " + m.error();
        return obs;
    }
    // The slant a little ahead on the path, where the camera is going.
    if (contourPreviewMm_ > 0.0 && focalPx_ > 0.0 && contourPath_ && cameraInBase &&
        m->positionMm.z() > 0.0) {
        Eigen::Vector3d along = contourPath_->endMm - contourPath_->startMm;
        along.z() = 0.0;
        const Eigen::Vector3d inCamera = cameraInBase->linear().transpose() * along.normalized();
        const Eigen::Vector2d image(inCamera.x(), inCamera.y());
        if (image.norm() > 1e-3) {
            const double px = contourPreviewMm_ * focalPx_ / m->positionMm.z();
            const Eigen::Vector2d step = image.normalized() * px;
            const cv::Point2i ahead(centre.x + static_cast<int>(std::lround(step.x())),
                                    centre.y + static_cast<int>(std::lround(step.y())));
            auto preview = tracker_.measureAtPixel(frame, ahead);
            if (preview && preview->slantValid) {
                m->normal = preview->normal;
                m->pitchRad = preview->pitchRad;
                m->rollRad = preview->rollRad;
                m->slantValid = true;
            }
        }
    }
    obs.status = TargetStatus::Locked;
    obs.centroidPx = cv::Point2d(centre.x, centre.y);
    obs.heightMm = m->positionMm.z();
    obs.pitchRad = m->pitchRad;
    obs.rollRad = m->rollRad;
    obs.quality.validPoints = m->windowPoints;
    obs.quality.planeResidualMm = m->planeResidualMm;
    obs.quality.planeInliers = m->planeInliers;
    obs.quality.identityConfidence = 1.0;
    obs.quality.visibleAreaRatio = 1.0;
    obs.quality.windowGrowthPx = m->windowGrowthPx;
    // Contour following acts on depth and slant; the lateral axes and yaw come from the path.
    obs.quality.trusted = {true, true, true, m->slantValid, m->slantValid, true};
    // Surface frame: z along the normal toward the camera, x along the camera's x projected on it.
    const Eigen::Vector3d z = m->normal.normalized();
    Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z * z.x();
    if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - z * z.y();
    x.normalize();
    obs.pose = Pose::Identity();
    obs.pose.linear().col(0) = x;
    obs.pose.linear().col(1) = z.cross(x);
    obs.pose.linear().col(2) = z;
    obs.pose.translation() = m->positionMm;
    if (!m->slantValid) obs.reason = "slant not measured: " + m->slantProblem;
    return obs;
}

}  // namespace vgr
