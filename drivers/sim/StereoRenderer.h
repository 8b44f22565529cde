#pragma once
// The simulated stereo camera: ray casts the scene per pixel (each object only inside its
// projected bounding box) and turns the true depth into what a stereo matcher delivers: depth
// noise from a disparity noise figure (z = f*B / (d + n), so it grows with z^2), no depth on
// untextured surfaces or where the pattern's local contrast is low, holes along depth edges and
// in the left-right occlusion band, and rare false matches far behind the scene. Invalid
// points are (0,0,0). Not thread safe: one renderer per rendering thread (it reuses buffers and
// keeps one helper thread for casting a car's rows in halves).

#include "core/camera/Frame.h"
#include "core/geometry/Pose.h"
#include "drivers/sim/CarBody.h"
#include "drivers/sim/PrintedPattern.h"
#include "drivers/sim/Scene.h"
#include "drivers/sim/WorkerThread.h"

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace vgr::sim {

Intrinsics intrinsicsOf(const CameraModel& camera);

class StereoRenderer {
  public:
    explicit StereoRenderer(const Scene& scene);
    ~StereoRenderer();

    const Intrinsics& intrinsics() const { return intrinsics_; }

    // Fills frame.left, frame.cloud and (if `renderRight`) frame.right; leaves sequence and
    // time alone. `objectPoses[i]` is the pose of scene.objects[i] at capture. The noise of
    // the frame depends on `noiseSeed` only.
    void render(const Pose& cameraInBase, const std::vector<Pose>& objectPoses,
                std::uint64_t noiseSeed, bool renderRight, Frame& frame);

    // The first true surface along one ray from the camera centre (`directionInCamera` with
    // z = 1, so the returned depth is along the optical axis): depth and normal in the camera
    // frame, towards the camera. Nothing when the ray hits nothing.
    struct SurfaceHit {
        double depthMm = 0.0;
        Eigen::Vector3d normalInCamera = Eigen::Vector3d(0.0, 0.0, -1.0);
    };
    std::optional<SurfaceHit> castRay(const Pose& cameraInBase,
                                      const std::vector<Pose>& objectPoses,
                                      const Eigen::Vector3d& directionInCamera) const;

    // The noise-free depth (mm along the optical axis, 0 = nothing) of the last render's left
    // view, for tests.
    const cv::Mat& trueDepth() const { return depthLeft_; }

  private:
    struct ObjectLook;
    void castView(const Pose& viewInBase, const std::vector<Pose>& objectPoses, cv::Mat& depth,
                  cv::Mat& shade, cv::Mat& textured);
    void castBackground(const Pose& viewInBase, cv::Mat& depth, cv::Mat& shade,
                        cv::Mat& textured) const;
    void castObject(std::size_t index, const Pose& viewInBase, const Pose& objectInBase,
                    cv::Mat& depth, cv::Mat& shade, cv::Mat& textured);
    // Fills carNearest_ inside `region`: per pixel, the nearest depth at which the body can
    // be, +inf where it cannot be at all.
    void nearestCarDepth(const CarBody& car, const Pose& carInView, const cv::Rect& region);
    // Which left pixels a stereo matcher would measure.
    void matchability(cv::Mat& valid);
    void toImage(const cv::Mat& shade, cv::RNG& rng, cv::Mat& image);
    void distortionMaps(const std::array<double, 5>& coefficients, cv::Mat& mapX,
                        cv::Mat& mapY) const;

    Scene scene_;
    Intrinsics intrinsics_;
    std::vector<double> rayX_;  // (u - cx) / fx per column
    std::vector<double> rayY_;  // (v - cy) / fy per row
    std::vector<std::unique_ptr<ObjectLook>> looks_;
    std::optional<PrintedPattern> tablePattern_;
    cv::Mat sensorNoise_;  // a fixed noise tile, shifted randomly per frame

    cv::Mat depthLeft_, shadeLeft_, texturedLeft_;
    cv::Mat depthRight_, shadeRight_, texturedRight_;
    cv::Mat carNearest_;
    std::unique_ptr<WorkerThread> rowWorker_;  // made on the first car cast in halves
    // The poses the buffers of each view were cast for.
    struct CastPoses {
        Pose viewInBase = Pose::Identity();
        std::vector<Pose> objectPoses;
        bool valid = false;
        bool matches(const Pose& view, const std::vector<Pose>& objects) const;
        void remember(const Pose& view, const std::vector<Pose>& objects);
    };
    CastPoses leftCast_, rightCast_, actualRightCast_;
    // With a right-camera offset: its image is cast from where it really stands.
    cv::Mat depthActualRight_, shadeActualRight_, texturedActualRight_;
    // With lens distortion: per distorted pixel, where the ideal render is sampled.
    cv::Mat distortLeftX_, distortLeftY_, distortRightX_, distortRightY_;
    cv::Mat valid_, disparity_, scratchA_, scratchB_, squares_;
    // Kept between frames so a frame allocates nothing but its outputs.
    cv::Mat disparityMax_, disparityMin_, noisyShade_;
    std::vector<float> rightNearest_;
};

}  // namespace vgr::sim
