#include "CellWindowFixture.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTest>

#include "tests/SanitizerScale.h"

#include <cmath>

namespace vgr::test {

double CellWindowFixture::scaleFromEnvironment(const char* name) {
    return test::scaleFromEnvironment(name);
}

CellWindowFixture::CellWindowFixture(const std::string& uri, bool needsTruth, Clock clock)
    : clock_(clock) {
    wall_.start();
    // A settings file of its own: no remembered geometry or dock layout from earlier runs.
    store_ = std::make_unique<QSettings>(settingsDir_.filePath("vgr-operator.ini"),
                                         QSettings::IniFormat);
    app::AppOptions options;
    options.simulatedClock = clock == Clock::Simulated;
    options.simulatedClockSlowdown = simulatedClockSlowdown();
    auto opened = app::CellSession::open(uri, options);
    if (!opened) {
        error_ = opened.error();
        return;
    }
    cell_ = std::move(opened).value();
    if (needsTruth && !cell_->simCell()) {
        error_ = uri + " is not a simulated cell: the tests need its ground truth";
        return;
    }
    if (clock == Clock::Simulated && !cell_->simulatedClock()) {
        error_ = uri + " cannot run on the simulated clock";
        return;
    }
    window_ = std::make_unique<ui::MainWindow>(cell_->session(), *store_,
                                               QStringList{QString::fromStdString(uri)});
    recorder_ = std::make_unique<app::CellRecorder>(*cell_);
    window_->setRecorder(recorder_.get());
    window_->setPlayback(cell_->playback());
    stereoTab_ = std::make_unique<app::StereoTabBinding>(*window_, *cell_);
    window_->resize(1500, 920);
    window_->show();
    if (!QTest::qWaitForWindowExposed(window_.get())) error_ = "the window was never exposed";
}

CellWindowFixture::~CellWindowFixture() {
    // As the app does: the window lets go of the session before the cell stops and joins.
    if (window_) window_->setRecorder(nullptr);
    if (window_) window_->setSession(nullptr);
    stereoTab_.reset();
    window_.reset();
    recorder_.reset();
    cell_.reset();
}

double CellWindowFixture::now() const {
    if (clock_ == Clock::Simulated) return cell_->simCell()->now();
    return static_cast<double>(wall_.nsecsElapsed()) * 1e-9;
}

// On the simulated clock a wait is bounded in wall time too, however slow the machine: by then
// a test has failed anyway, and it must not hang.
namespace {
constexpr double kWallPerSimulatedSecond = 20.0;
constexpr double kWallSlackS = 10.0;
}  // namespace

std::shared_ptr<const SessionSnapshot> CellWindowFixture::waitFor(
    const std::function<bool(const SessionSnapshot&)>& done, double timeoutS) {
    QElapsedTimer wall;
    wall.start();
    const double wallLimitS =
        kWallPerSimulatedSecond * simulatedClockSlowdown() * timeoutS + kWallSlackS;
    const double until = now() + timeoutS;
    std::shared_ptr<const SessionSnapshot> last;
    while (now() < until && static_cast<double>(wall.elapsed()) < 1000.0 * wallLimitS) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        last = session().snapshot();
        if (last && done(*last)) return last;
        QTest::qWait(clock_ == Clock::Simulated ? 2 : 10);
    }
    return last;
}

void CellWindowFixture::pump(double seconds) {
    if (clock_ == Clock::RealTime) {
        QTest::qWait(static_cast<int>(seconds * 1000.0));
        return;
    }
    QElapsedTimer wall;
    wall.start();
    const double wallLimitS =
        kWallPerSimulatedSecond * simulatedClockSlowdown() * seconds + kWallSlackS;
    const double until = now() + seconds;
    while (now() < until && static_cast<double>(wall.elapsed()) < 1000.0 * wallLimitS)
        QTest::qWait(2);
}

std::optional<QPoint> CellWindowFixture::pixelOf(const Eigen::Vector3d& pointInBase) const {
    const auto px = cell_->simCell()->project(pointInBase);
    if (!px) return std::nullopt;
    return QPoint(static_cast<int>(std::lround(px->x())), static_cast<int>(std::lround(px->y())));
}

Eigen::Vector3d CellWindowFixture::trackTargetInBase() const {
    return objectInBase(cell_->simCell()->scene().defaults.trackTarget);
}

Eigen::Vector3d CellWindowFixture::objectInBase(const std::string& name) const {
    const sim::SimCell& c = *cell_->simCell();
    const sim::CellTruth truth = c.truthAt(c.now());
    const sim::ObjectTruth* target = truth.find(name);
    if (target == nullptr) return Eigen::Vector3d::Constant(std::nan(""));
    return target->poseInBase.translation();
}

Eigen::Vector3d CellWindowFixture::cameraInBase() const {
    const sim::SimCell& c = *cell_->simCell();
    return c.truthAt(c.now()).cameraInBase.translation();
}

Eigen::Vector3d CellWindowFixture::inCameraFrame(const Eigen::Vector3d& pointInBase) const {
    const sim::SimCell& c = *cell_->simCell();
    return c.truthAt(c.now()).cameraInBase.inverse() * pointInBase;
}

double CellWindowFixture::trackingCentreXMm() const {
    const auto s = cell_->session().snapshot();
    return s ? s->heldAtMm.x() : 0.0;
}

}  // namespace vgr::test
