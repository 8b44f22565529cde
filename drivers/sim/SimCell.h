#pragma once
// The simulated cell: a scene, a simulated stereo camera on the flange of a simulated robot, and
// the clock that drives them. The camera renders from the robot's current tool pose, so a
// controller that moves the robot really closes the loop.
//
// Two ways to run it:
//  - lockstep: the owner calls advanceTo(t) on its own thread; robot dynamics step at 1 kHz and
//    frames are rendered when due. Same scene and seed give the same frames bit for bit.
//  - real time: startRealtime() runs the robot and the camera on their own threads against the
//    steady clock (for the GUI); stopRealtime() joins them with a bounded wait.
// Ground truth (true object and camera poses) is exposed here only, never in a Frame.

#include "core/geometry/Pose.h"
#include "core/stereo/StereoPipeline.h"
#include "drivers/Camera.h"
#include "drivers/Robot.h"
#include "drivers/sim/Scene.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vgr::sim {

struct ObjectTruth {
    std::string name;
    Pose poseInBase = Pose::Identity();  // top face centre, x along the object's length
    Eigen::Vector3d sizeMm = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocityMmS = Eigen::Vector3d::Zero();
    ObjectShape shape = ObjectShape::Plate;  // a disc's outline has no axis to yaw against
};

struct CellTruth {
    double timeS = 0.0;
    std::uint64_t frameSequence = 0;       // the frame this truth belongs to (0 = not a frame)
    Pose cameraInBase = Pose::Identity();  // true left-camera pose at capture
    std::vector<ObjectTruth> objects;
    // The true surface under the optical axis (image centre) of this frame, noise-free: its
    // depth along the axis (0 = nothing there) and its normal in the camera frame (toward the
    // camera). What contour-following reports are measured against.
    double centreDepthMm = 0.0;
    Eigen::Vector3d centreNormalInCamera = Eigen::Vector3d(0.0, 0.0, -1.0);
    const ObjectTruth* find(const std::string& name) const;
};

class SimCell {
  public:
    SimCell(Scene scene, std::uint64_t seed);
    // A cell whose camera knows it (simulatedCellBehind): the driver factory's way.
    static std::shared_ptr<SimCell> create(Scene scene, std::uint64_t seed);
    ~SimCell();
    SimCell(const SimCell&) = delete;
    SimCell& operator=(const SimCell&) = delete;

    const Scene& scene() const;
    std::shared_ptr<Camera> camera();  // facade; shares this cell
    std::shared_ptr<Robot> robot();    // facade; shares this cell

    // Lockstep: advances the simulated clock to `timeS` (never backwards). Returns the frames
    // completed (delivered) on the way, oldest first; the newest is also in camera()->frames().
    std::vector<std::shared_ptr<const Frame>> advanceTo(double timeS);
    double now() const;

    // Real time. `threadPriority` > 0 asks for real-time (SCHED_FIFO) priority for the cell's
    // camera and robot threads: they stand in for devices with their own processors, which the
    // load on this computer does not slow down (soak and latency runs ask for it).
    Status startRealtime(int threadPriority = 0);
    // What the cell's threads got from the last startRealtime().
    std::string realtimeSchedulingNote() const;
    void stopRealtime();
    bool realtimeRunning() const;

    // Truth at an arbitrary time (object poses from their motion, camera from the robot's
    // actual pose if `timeS` is now, else the last recorded one), and truth of a given frame.
    CellTruth truthAt(double timeS) const;
    std::optional<CellTruth> truthOfFrame(std::uint64_t sequence) const;  // recent frames only

    // An external robot carries the camera (a real driver, or the virtual EGM controller): the
    // camera renders from, and the truth reports, the tool pose `source` gives for a time on
    // this cell's clock instead of the simulated arm's. Set before startRealtime(); the source
    // is called from the cell's threads and must not call back into the cell.
    void followExternalTool(std::function<Pose(double timeS)> source);

    // The hand-moved target: the operator drags it; while set, this pose replaces its motion.
    void setObjectOverride(const std::string& name, std::optional<Pose> poseInBase);
    // Slides an object on its own plane to under a pixel of the current left image, as the
    // paper's operator moved the Perspex plate; false when the pixel's ray misses that plane.
    bool slideObjectToPixel(const std::string& name, const Eigen::Vector2d& pixel);

    // With "depth": "matched": where the tracker expects its target in the next frames; the
    // matcher then matches that region and band at full quality and the rest of the frame at
    // half resolution (StereoPipeline::processFocused). Nothing: the whole frame at full
    // quality. Any thread.
    void setStereoFocus(std::optional<stereo::StereoFocus> focus);

    // Projects a base-frame point into the current left image (pixels), for tests and defaults.
    std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& pointInBase) const;
    // The true surface point (base frame, noise-free) under a pixel of a frame's left image, by
    // that frame's truth: what an operator clicking the pixel pointed at. Nothing where the
    // pixel's ray meets no surface. The scenes' pinhole model (no lens distortion undone).
    std::optional<Eigen::Vector3d> surfacePointAtPixel(const CellTruth& truth,
                                                       const Eigen::Vector2d& pixel) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// What only a simulator has (the ground truth, the hand-moved target, lockstep stepping) is not
// part of the Camera and Robot interfaces every cell has: a runner or the window asks for it
// here. The cell behind a camera made by SimCell::create, else nullptr (real hardware).
std::shared_ptr<SimCell> simulatedCellBehind(const Camera& camera);

}  // namespace vgr::sim
