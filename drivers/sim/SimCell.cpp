#include "drivers/sim/SimCell.h"

#include "drivers/sim/SimCellCore.h"
#include "drivers/sim/SimFacades.h"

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

SimCell::~SimCell() { impl_->core->stopRealtime(); }

const Scene& SimCell::scene() const { return impl_->core->scene(); }
std::shared_ptr<Camera> SimCell::camera() { return impl_->camera; }
std::shared_ptr<Robot> SimCell::robot() { return impl_->robot; }

std::vector<std::shared_ptr<const Frame>> SimCell::advanceTo(double timeS) {
    return impl_->core->advanceTo(timeS);
}
double SimCell::now() const { return impl_->core->now(); }

Status SimCell::startRealtime() { return impl_->core->startRealtime(impl_->core); }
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

std::optional<Eigen::Vector2d> SimCell::project(const Eigen::Vector3d& pointInBase) const {
    return impl_->core->project(pointInBase);
}

}  // namespace vgr::sim
