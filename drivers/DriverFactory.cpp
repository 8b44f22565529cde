#include "drivers/DriverFactory.h"

#include "drivers/egm/EgmDriver.h"
#include "drivers/playback/PlaybackCamera.h"
#include "drivers/sim/SimCell.h"

namespace vgr {

namespace {

// The robot side of a camera-only source (a playback): it never moves, and says why.
class NoRobot final : public Robot {
  public:
    explicit NoRobot(std::string why) : why_(std::move(why)) {}
    Status connect() override { return Status::failure(why_); }
    void disconnect() override {}
    Status setEnabled(bool) override { return Status::failure(why_); }
    Status send(const RobotCommand&) override { return Status::failure(why_); }
    void stopNow() override {}
    RobotState state() const override { return RobotState{}; }
    std::string describe() const override { return "no robot (" + why_ + ")"; }
    void setErrorHandler(std::function<void(const std::string&)>) override {}

  private:
    std::string why_;
};

}  // namespace

Result<DriverSet> makeDrivers(const std::string& uri, const DriverOptions& options) {
    using R = Result<DriverSet>;
    const auto colon = uri.find(':');
    const std::string scheme = uri.substr(0, colon);
    const std::string rest = colon == std::string::npos ? "" : uri.substr(colon + 1);

    if (scheme == "sim") {
        auto scene = sim::loadScene(rest.empty() ? "paper-tracking" : rest);
        if (!scene) return R::failure("driver '" + uri + "': " + scene.error());
        // Both faces keep the cell alive (shared ownership of the cell, pointing at its face).
        const auto cell = sim::SimCell::create(std::move(scene).value(), options.seed);
        DriverSet set;
        set.camera = std::shared_ptr<Camera>(cell, cell->camera().get());
        set.robot = std::shared_ptr<Robot>(cell, cell->robot().get());
        return set;
    }
    if (scheme == "playback") {
        if (rest.empty()) return R::failure("driver '" + uri + "': give the folder, playback:DIR");
        auto camera = PlaybackCamera::open(rest);
        if (!camera) return R::failure("driver '" + uri + "': " + camera.error());
        DriverSet set;
        set.camera = camera.value();
        set.robot = std::make_shared<NoRobot>("a playback has no robot");
        return set;
    }
    if (scheme == "egm")
        return R::failure("driver '" + uri +
                          "': egm is a robot; give it with --robot and keep a camera driver");
    if (scheme == "stereo")
        return R::failure("driver '" + uri +
                          "': the stereo driver is not part of this version; use sim or "
                          "playback:DIR");
    return R::failure("driver '" + uri + "': unknown scheme '" + scheme +
                      "' (expected sim, sim:SCENE, playback:DIR)");
}

Result<std::shared_ptr<Robot>> makeRobot(const std::string& uri, std::function<double()> clock,
                                         const egm::EgmSettings* egmSettings) {
    using R = Result<std::shared_ptr<Robot>>;
    if (uri.rfind("egm:", 0) != 0) return R::failure("robot '" + uri + "': expected egm:HOST:PORT");
    auto settings = egm::egmSettingsFromAddress(uri.substr(4));
    if (!settings) return R::failure("robot '" + uri + "': " + settings.error());
    if (egmSettings) settings = *egmSettings;
    return std::shared_ptr<Robot>(
        std::make_shared<egm::EgmDriver>(settings.value(), std::move(clock)));
}

}  // namespace vgr
