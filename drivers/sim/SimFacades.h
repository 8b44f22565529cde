#pragma once
// The Camera and Robot faces of the simulated cell. Both share the cell's core; every call
// returns at once (the simulated robot's I/O is a mutex-guarded queue, not a socket).

#include "drivers/Camera.h"
#include "drivers/Robot.h"

#include <memory>

namespace vgr::sim {

class SimCell;
class SimCellCore;

class SimCamera final : public Camera, public StereoMatching {
  public:
    explicit SimCamera(std::shared_ptr<SimCellCore> core);
    // Lockstep: enables frame publishing; real time: the cell's camera thread starts rendering.
    Status start() override;
    void stop() override;
    bool running() const override;
    Intrinsics intrinsics() const override;
    FrameMailbox& frames() override;
    std::string describe() const override;
    void setErrorHandler(ErrorHandler handler) override;
    // Only with "depth": "matched"; a ray-cast camera has no matcher.
    StereoMatching* stereoMatching() override;

    void setStereoFocus(std::optional<stereo::StereoFocus> focus) override;
    Status setMatcherSettings(const stereo::StereoMatcherSettings& settings) override;
    stereo::StereoMatcherSettings matcherSettings() const override;
    double frameIntervalS() const override;
    std::shared_ptr<const stereo::StereoView> newestStereoView() const override;

    // The cell this camera belongs to, when it was made by SimCell::create.
    void setOwner(std::weak_ptr<SimCell> owner) { owner_ = std::move(owner); }
    std::shared_ptr<SimCell> owner() const { return owner_.lock(); }

  private:
    std::shared_ptr<SimCellCore> core_;
    std::weak_ptr<SimCell> owner_;
};

class SimRobot final : public Robot {
  public:
    explicit SimRobot(std::shared_ptr<SimCellCore> core);
    Status connect() override;
    void disconnect() override;
    Status setEnabled(bool enabled) override;
    Status send(const RobotCommand& command) override;
    void stopNow() override;
    RobotState state() const override;
    std::string describe() const override;
    std::optional<RobotCapabilities> capabilities() const override;
    void setErrorHandler(std::function<void(const std::string&)> handler) override;

  private:
    std::shared_ptr<SimCellCore> core_;
};

}  // namespace vgr::sim
