#pragma once
// The perception step of the paper, frame by frame: select a target by a click, then follow it
// from organized point clouds, with a constant-velocity filter that carries its identity through
// identical neighbours and occlusion. Pure: no threads, no I/O; the runtime calls it from its
// tracker thread. Buffers are kept between frames, so a frame allocates nothing new beyond the
// observation it returns.

#include "core/camera/Frame.h"
#include "core/common/Status.h"
#include "core/geometry/Pose.h"
#include "core/perception/BlobAnalyzer.h"
#include "core/perception/ImageReacquirer.h"
#include "core/perception/PartialViewLocator.h"
#include "core/perception/PerceptionConfig.h"
#include "core/perception/SquareOutline.h"
#include "core/perception/SurfaceMeasurer.h"
#include "core/perception/TargetAssociator.h"
#include "core/perception/TargetMotionFilter.h"
#include "core/perception/TargetObservation.h"
#include "core/perception/YawRateFit.h"

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <optional>
#include <string>
#include <vector>

namespace vgr {

class TargetTracker {
  public:
    // An invalid `config` leaves the defaults in place; configure() says what is wrong.
    explicit TargetTracker(const PerceptionConfig& config = {});

    // Fails, and keeps the previous settings, when a field is out of range.
    Status configure(const PerceptionConfig& config);
    const PerceptionConfig& config() const { return config_; }

    // The paper's selection: the height under the click (5x5 window, grown until valid), the
    // band-pass around it, and the blob under the click or nearest to it. Locked starts tracking;
    // anything else leaves the tracker without a target.
    TargetObservation select(const Frame& frame, cv::Point2i click);

    // One tracking step. The second form first moves the track into the current camera frame:
    // `cameraMotionSinceLastFrame` is the pose of this frame's camera in the previous frame's.
    TargetObservation update(const Frame& frame);
    TargetObservation update(const Frame& frame, const Pose& cameraMotionSinceLastFrame);

    // The camera's intrinsics, for finding a target in the left image where depth cannot see it
    // (PerceptionConfig::imageReacquire); without them that search is off.
    void setIntrinsics(const Intrinsics& intrinsics) { intrinsics_ = intrinsics; }

    void reset();
    bool hasTarget() const { return state_ == TrackState::Tracking; }

    // No blob: position, slant and plane at a pixel (contour following: the height of the centre
    // pixel and the slant along x and y there). The slant patch is (2 * patchHalfPx + 1)^2.
    Result<SurfaceMeasurement> measureAtPixel(const Frame& frame, cv::Point2i pixel,
                                              int patchHalfPx = 15);

  private:
    enum class TrackState { Idle, Tracking, Lost };

    TargetObservation step(const Frame& frame, const Pose* cameraMotion);
    TargetObservation baseObservation(const Frame& frame) const;
    void findCandidates(const Frame& frame, double bandCentreMm, double bandHalfWidthMm,
                        TargetObservation& obs);
    void rememberSize(const SurfaceMeasurement& m, bool first);
    bool measureChosen(const Frame& frame, const BlobCandidate& chosen, double areaRatio,
                       TargetObservation& obs);
    SurfaceMeasurement lastMeasurement_;
    void fillPredicted(TargetObservation& obs, double timeS) const;
    // Of the turns of `axisRad` by the outline's period (180 or 90 degrees), the one nearest the
    // tracked yaw: the yaw loop then turns the short way.
    double continuousYaw(double axisRad) const;
    // The blob's yaw and whether it is trusted, by the outline's symmetry (TargetTrackerYaw.cpp).
    struct OutlineYaw {
        double yawRad = 0.0;
        bool trusted = false;
        OutlineSymmetry symmetry = OutlineSymmetry::Unknown;
    };
    OutlineYaw measureOutlineYaw(const Blob& blob, double areaRatio);
    void distrustOutlier(TargetObservation& obs) const;
    TargetObservation finish(TargetObservation obs) const;
    PartialViewInput partialViewInput(const Frame& frame, const BlobCandidate& chosen,
                                      const TargetObservation& obs) const;
    // The target frame from its surface normal (toward the camera) and the image angle of its
    // major axis.
    static Eigen::Matrix3d orientationFrom(double pitchRad, double rollRad, double yawRad);
    // Nothing beside the chosen blob hides a part of its outline (OutlineWholeness).
    bool outlineIsWhole(const Frame& frame, const BlobCandidate& chosen,
                        const TargetObservation& obs) const;
    void rememberSpan(const Frame& frame, const BlobCandidate& chosen, const TargetObservation& obs,
                      bool first);
    // Feeds a partly hidden target's edge-based centre to the filter; false when it could not
    // be located (the filter then coasts in x, y).
    bool measurePartlyHidden(const Frame& frame, const BlobCandidate& chosen,
                             TargetObservation& obs);
    void advanceYaw(double timeS, const Pose* cameraMotion);
    // The target's centre in the left image from its appearance (ImageReacquirer), near the
    // prediction, at `depthMm`; `onlyWithoutDepth`: only where depth has nothing there.
    struct ImagePosition {
        cv::Point2d centrePx;
        Eigen::Vector3d positionMm = Eigen::Vector3d::Zero();
        double sigmaXyMm = 0.0;
        double score = 0.0;
        double fromPredictionMm = 0.0;
        std::string summary() const;
    };
    std::optional<ImagePosition> matchInImage(const Frame& frame, double depthMm,
                                              bool onlyWithoutDepth);
    // A partly hidden target whose edges were not found: x, y from the image, z from depth.
    bool measureXyInImage(const Frame& frame, TargetObservation& obs);
    // Where depth misses the predicted target: x, y from the image, depth predicted.
    bool reacquireInImage(const Frame& frame, TargetObservation& obs);
    void rememberAppearance(const Frame& frame, const TargetObservation& obs);

    PerceptionConfig config_;
    BlobAnalyzer blobAnalyzer_;
    SurfaceMeasurer measurer_;
    PartialViewLocator partialView_;
    SquareOutline squareOutline_;
    ImageReacquirer imageReacquirer_;
    std::optional<Intrinsics> intrinsics_;
    TargetMotionFilter filter_;

    cv::Mat mask_;
    std::vector<Blob> blobs_;
    std::vector<BlobCandidate> candidates_;

    TrackState state_ = TrackState::Idle;
    TrackPrediction reference_;  // size, depth, last position of the target
    double lastMeasuredS_ = 0.0;
    double lastCleanViewS_ = -1e9;      // the whole target seen, every axis measured
    Pose lastPose_ = Pose::Identity();  // camera frame of the last frame
    double lastRollRad_ = 0.0, lastPitchRad_ = 0.0, lastYawRad_ = 0.0;
    bool haveYaw_ = false;
    // The outline's symmetry from the last whole view: the period of the yaw's ambiguity.
    OutlineSymmetry outline_ = OutlineSymmetry::Unknown;
    // The yaw turns (a target on a curved path, on a turntable): its rate carries the yaw, and
    // with it the partial-view axes, through frames where it cannot be measured.
    double yawRateRadS_ = 0.0;
    // The same rate fitted over the last clean views, given to control only when significant.
    YawRateFit yawFit_;
    double stepTimeS_ = 0.0;                            // of the previous frame
    double stepDtS_ = 0.0;                              // since the previous frame
    Eigen::Vector2d sizeMm_ = Eigen::Vector2d::Zero();  // full length along major, minor axis
    int fullViewsSinceSpan_ = 0;
    bool referenceCutByBorder_ = false;  // selected while the image border cut the target
    cv::Point2d lastCentroidPx_;
};

}  // namespace vgr
