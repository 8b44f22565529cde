#pragma once
// The tracker side of the runtime: one call per camera frame. It applies the operator's pending
// request (select a target, pick contour points, forget the target), runs perception, and
// returns the observation to publish. In contour mode it measures the surface under the image
// centre instead of a blob. Runs on the tracker thread, or inline in lockstep runs.

#include "core/camera/Frame.h"
#include "core/perception/TargetTracker.h"
#include "core/runtime/OperatorSession.h"
#include "core/runtime/PoseHistory.h"

#include <Eigen/Core>

#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace vgr {

// A contour path picked on the image: surface points and normals in the base frame.
struct ContourPath {
    Eigen::Vector3d startMm = Eigen::Vector3d::Zero();
    Eigen::Vector3d endMm = Eigen::Vector3d::Zero();
    Eigen::Vector3d startNormal = Eigen::Vector3d::UnitZ();  // away from the surface
    ContourPoints pixels;
};

struct TrackingResult {
    std::shared_ptr<const TargetObservation> observation;
    std::optional<ContourPath> contourPath;       // set on the frame that resolved contour points
    std::string problem;                          // why a request could not be done
    std::optional<ContourPoints> contourRequest;  // the picked points a contour result is for
    // The time perception took on this frame; absent when nothing ran (no target, no contour).
    std::optional<double> perceptionMs;
};

class TrackingStage {
  public:
    explicit TrackingStage(const PerceptionConfig& config, const PoseHistory& cameraPoses);

    // Operator requests; thread-safe, applied on the next frame.
    void requestSelect(cv::Point2i pixel);
    void requestContour(const ContourPoints& points);
    void requestForget();

    TrackingResult process(const Frame& frame);

    // The camera's intrinsics: the tracker finds a target in the left image with them where
    // depth cannot see it, and contour following turns its preview into an image offset.
    void setIntrinsics(const Intrinsics& intrinsics) {
        focalPx_ = intrinsics.fx;
        tracker_.setIntrinsics(intrinsics);
    }
    // Contour following: how far ahead along the path (mm) the surface slant is measured, so the
    // camera turns with a slope as it arrives instead of after it (0 = under the centre).
    void setContourPreview(double mm) { contourPreviewMm_ = mm; }

  private:
    enum class Request { None, Select, Contour, Forget };
    enum class Mode { Idle, Target, Surface };

    TrackingResult resolveContour(const Frame& frame, const ContourPoints& points,
                                  const std::optional<Pose>& cameraInBase);
    TargetObservation surfaceObservation(const Frame& frame,
                                         const std::optional<Pose>& cameraInBase);

    TargetTracker tracker_;
    const PoseHistory& cameraPoses_;
    std::mutex requestMutex_;
    Request request_ = Request::None;
    cv::Point2i selectPixel_;
    ContourPoints contourPoints_;
    Mode mode_ = Mode::Idle;
    std::optional<Pose> previousCameraInBase_;
    std::optional<ContourPath> contourPath_;
    double contourPreviewMm_ = 0.0;
    double focalPx_ = 0.0;
};

}  // namespace vgr
