#include "app/CellSession.h"

#include "app/StereoMatcherFocus.h"
#include "drivers/CameraMountedRobot.h"
#include "drivers/playback/PlaybackCamera.h"
#include "drivers/sim/SimCell.h"

#include <chrono>

namespace vgr::app {

namespace {

double steadySeconds() {
    static const auto epoch = std::chrono::steady_clock::now();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch).count();
}

}  // namespace

Result<std::unique_ptr<CellSession>> CellSession::open(const std::string& uri,
                                                       const AppOptions& options) {
    if (uri.rfind("cell:", 0) == 0) {
        auto cell = loadCell(uri.substr(5));
        if (!cell) return Result<std::unique_ptr<CellSession>>::failure(cell.error());
        auto opened = open(cell.value(), options);
        if (opened) opened.value()->uri_ = uri;
        return opened;
    }
    CellFile cell = cellFromDriverUri(uri);
    if (!options.robot.empty()) cell.robotUri = options.robot;
    return open(cell, options);
}

Result<std::unique_ptr<CellSession>> CellSession::open(const CellFile& cellFile,
                                                       const AppOptions& options) {
    using R = Result<std::unique_ptr<CellSession>>;
    DriverOptions driverOptions;
    driverOptions.seed = options.seed;
    driverOptions.clock = steadySeconds;  // a real camera stamps its frames on the runtime's clock
    driverOptions.stereoCamera = cellFile.stereoCamera;
    driverOptions.calibrationFile = cellFile.calibrationFile;
    driverOptions.matcher = cellFile.stereoMatcher;
    auto drivers = makeDrivers(cellFile.cameraUri, driverOptions);
    if (!drivers) return R::failure(drivers.error());

    std::unique_ptr<CellSession> cell(new CellSession);
    cell->uri_ = cellFile.cameraUri;
    cell->cellFile_ = cellFile;
    cell->drivers_ = std::move(drivers).value();
    DriverSet& d = cell->drivers_;
    cell->simulator_ = sim::simulatedCellBehind(*d.camera);
    const std::shared_ptr<sim::SimCell>& simulator = cell->simulator_;

    // Configuration: the cell file, and what the arm reports where the file is silent (under an
    // egm robot, the simulated arm the virtual controller plays).
    auto config = makeCellConfiguration(options, cellFile, d.robot->capabilities());
    if (!config) return R::failure(config.error());
    cell->config_ = config.value();

    // An egm robot: the arm is a controller over EGM; the simulated camera rides on the pose it
    // reports (the cell's own arm stays unused).
    const bool externalRobot = cellFile.robotUri.rfind("egm:", 0) == 0;
    if (externalRobot && !simulator) {
        // A real camera on a real arm: both on the steady clock.
        auto robot =
            makeRobot(cellFile.robotUri, steadySeconds, cellFile.egm ? &*cellFile.egm : nullptr);
        if (!robot) return R::failure(robot.error());
        d.robot = robot.value();
    } else if (externalRobot) {
        std::weak_ptr<sim::SimCell> weakCell = simulator;
        auto robot = makeRobot(
            cellFile.robotUri,
            [weakCell] {
                const auto c = weakCell.lock();
                return c ? c->now() : 0.0;
            },
            cellFile.egm ? &*cellFile.egm : nullptr);
        if (!robot) return R::failure(robot.error());
        d.robot = robot.value();
        const Pose initial = simulator->scene().robot.initialToolInBase;
        simulator->followExternalTool([r = d.robot, initial](double t) {
            const RobotState s = r->state();
            return s.linkHealthy ? extrapolatedToolPose(s, t, 0.05)
                                 : (s.timestampS > 0.0 ? s.toolInBase : initial);
        });
    }
    // The simulated clock needs the cell's own arm: an external one moves in real time.
    const bool lockstep = simulator && !externalRobot && options.simulatedClock;
    if (simulator && !lockstep) {
        if (Status s = simulator->startRealtime(); !s)
            return R::failure("simulated cell: " + s.message());
    }
    const bool robotRequired = simulator || externalRobot;
    if (Status s = d.robot->connect(); !s && robotRequired)
        return R::failure("robot: " + s.message());
    if (Status s = d.robot->setEnabled(true); !s && robotRequired)
        return R::failure("robot: " + s.message());
    // A simulated matching camera takes the cell file's matcher too (its scene's otherwise), so
    // that the block the Stereo tab saves is the one the cell runs on when opened again.
    if (StereoMatching* matching = d.camera->stereoMatching();
        matching && cellFile.stereoMatcher && simulator) {
        if (Status s = matching->setMatcherSettings(*cellFile.stereoMatcher); !s)
            return R::failure(s.message());
    }
    if (Status s = d.camera->start(); !s) return R::failure("camera: " + s.message());

    std::shared_ptr<Robot> robot = d.robot;
    if (config->cameraMount)
        robot = std::make_shared<CameraMountedRobot>(robot, *config->cameraMount);
    const RobotPort port = robotPort(
        robot, simulator ? std::function<double()>([simulator] { return simulator->now(); })
                         : std::function<double()>(steadySeconds));
    RuntimeSettings settings = runtimeSettings(config.value());
    // The window decides when tracking starts (its "Start on click" setting).
    settings.startTrackingOnSelect = false;
    if (lockstep) {
        cell->lockstep_ = std::make_unique<PacedLockstepRuntime>(
            simulator, d.camera->intrinsics(), port, settings, options.simulatedClockSlowdown);
        cell->loop_ = cell->lockstep_.get();
        cell->lockstep_->start();
    } else {
        cell->realtime_ = std::make_unique<RealtimeRuntime>(d.camera->frames(),
                                                            d.camera->intrinsics(), port, settings);
        cell->loop_ = cell->realtime_.get();
        if (d.camera->stereoMatching()) {
            std::shared_ptr<Camera> camera = d.camera;
            const Intrinsics intrinsics = camera->intrinsics();
            cell->realtime_->setAfterFrameHook([camera, intrinsics](const TrackingResult& r) {
                focusStereoMatcher(*camera, r.observation.get(), intrinsics);
            });
        }
        cell->realtime_->start();
    }
    return cell;
}

std::function<void(cv::Point2i)> CellSession::handTargetMover() const {
    if (!simulator_) return {};
    const std::string name = simulator_->scene().defaults.trackTarget;
    if (name.empty()) return {};
    std::weak_ptr<sim::SimCell> cell = simulator_;
    return [cell, name](cv::Point2i px) {
        if (const auto c = cell.lock()) c->slideObjectToPixel(name, Eigen::Vector2d(px.x, px.y));
    };
}

CellFile CellSession::currentCell() const {
    CellFile cell = cellFile_;
    cell.gains = loop_->gains();
    cell.gainsProfile.clear();
    cell.motionLimits = config_.limits;
    cell.watchdog = config_.limits;
    cell.perception = config_.perception;
    if (StereoMatching* matching = drivers_.camera->stereoMatching())
        cell.stereoMatcher = matching->matcherSettings();
    if (!cell.robotLatencyS && !cell.robotUri.empty())
        cell.robotLatencyS = config_.control.robotLatencyS;
    return cell;
}

PlaybackTransport* CellSession::playback() const {
    return dynamic_cast<PlaybackCamera*>(drivers_.camera.get());
}

CellSession::~CellSession() {
    // Each stops the robot first, then joins its threads.
    if (realtime_) realtime_->shutdown();
    if (lockstep_) lockstep_->shutdown();
    if (drivers_.camera) drivers_.camera->stop();
    if (drivers_.robot) drivers_.robot->disconnect();
    if (simulator_) simulator_->stopRealtime();
}

}  // namespace vgr::app
