#include "drivers/sim/SimCell.h"

#include "drivers/sim/SimCellCore.h"
#include "drivers/sim/SimFacades.h"

#include <cmath>

namespace vgr::sim {

const ObjectTruth* CellTruth::find(const std::string& name) const {
    for (const auto& o : objects) {
        if (o.name == name) return &o;
    }
    return nullptr;
}

struct SimCell::Impl {
    std::shared_ptr<SimCellCore> core;
    std::shared_ptr<SimCamera> camera;
    std::shared_ptr<SimRobot> robot;
};

SimCell::SimCell(Scene scene, std::uint64_t seed) : impl_(std::make_unique<Impl>()) {
    impl_->core = std::make_shared<SimCellCore>(std::move(scene), seed);
    impl_->camera = std::make_shared<SimCamera>(impl_->core);
    impl_->robot = std::make_shared<SimRobot>(impl_->core);
}

std::shared_ptr<SimCell> SimCell::create(Scene scene, std::uint64_t seed) {
    auto cell = std::make_shared<SimCell>(std::move(scene), seed);
    cell->impl_->camera->setOwner(cell);
    return cell;
}

SimCell::~SimCell() { impl_->core->stopRealtime(); }

std::shared_ptr<SimCell> simulatedCellBehind(const Camera& camera) {
    const auto* simCamera = dynamic_cast<const SimCamera*>(&camera);
    return simCamera ? simCamera->owner() : nullptr;
}

const Scene& SimCell::scene() const { return impl_->core->scene(); }
std::shared_ptr<Camera> SimCell::camera() { return impl_->camera; }
std::shared_ptr<Robot> SimCell::robot() { return impl_->robot; }

std::vector<std::shared_ptr<const Frame>> SimCell::advanceTo(double timeS) {
    return impl_->core->advanceTo(timeS);
}
double SimCell::now() const { return impl_->core->now(); }

Status SimCell::startRealtime(int threadPriority) {
    return impl_->core->startRealtime(impl_->core, threadPriority);
}
std::string SimCell::realtimeSchedulingNote() const { return impl_->core->schedulingNote(); }
void SimCell::stopRealtime() { impl_->core->stopRealtime(); }
bool SimCell::realtimeRunning() const { return impl_->core->realtimeRunning(); }

CellTruth SimCell::truthAt(double timeS) const { return impl_->core->truthAt(timeS); }
std::optional<CellTruth> SimCell::truthOfFrame(std::uint64_t sequence) const {
    return impl_->core->truthOfFrame(sequence);
}

void SimCell::followExternalTool(std::function<Pose(double timeS)> source) {
    impl_->core->followExternalTool(std::move(source));
}

void SimCell::setStereoFocus(std::optional<stereo::StereoFocus> focus) {
    impl_->core->setStereoFocus(std::move(focus));
}

void SimCell::setObjectOverride(const std::string& name, std::optional<Pose> poseInBase) {
    impl_->core->setObjectOverride(name, poseInBase);
}

bool SimCell::slideObjectToPixel(const std::string& name, const Eigen::Vector2d& pixel) {
    const CellTruth truth = truthAt(now());
    const ObjectTruth* target = truth.find(name);
    if (target == nullptr) return false;
    const Intrinsics in = impl_->camera->intrinsics();
    // The pixel's ray in the base frame, cast onto the object's horizontal plane.
    const Eigen::Vector3d ray =
        truth.cameraInBase.linear() *
        Eigen::Vector3d((pixel.x() - in.cx) / in.fx, (pixel.y() - in.cy) / in.fy, 1.0);
    const Eigen::Vector3d origin = truth.cameraInBase.translation();
    const double planeZ = target->poseInBase.translation().z();
    if (std::abs(ray.z()) < 1e-6) return false;
    const double s = (planeZ - origin.z()) / ray.z();
    if (s <= 0.0) return false;
    Pose pose = target->poseInBase;
    pose.translation() = origin + s * ray;
    setObjectOverride(name, pose);
    return true;
}

std::optional<Eigen::Vector2d> SimCell::project(const Eigen::Vector3d& pointInBase) const {
    return impl_->core->project(pointInBase);
}

std::optional<Eigen::Vector3d> SimCell::surfacePointAtPixel(const CellTruth& truth,
                                                            const Eigen::Vector2d& pixel) const {
    return impl_->core->surfacePointAtPixel(truth, pixel);
}

}  // namespace vgr::sim
