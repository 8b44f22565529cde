#pragma once
// The whole application on the real-time simulated cell, as the operator sees it: a CellSession
// built from a driver URI (drivers + RealtimeRuntime, as app/GuiMain does) and a MainWindow on
// it, shown on the test's X server. Ground truth comes from the simulated cell.

#include "app/CellRecorder.h"
#include "app/CellSession.h"
#include "app/StereoTabBinding.h"
#include "drivers/sim/SimCell.h"
#include "ui/MainWindow.h"

#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace vgr::test {

class CellWindowFixture {
  public:
    // How a simulated cell keeps time. Simulated: in lockstep, never ahead of the wall clock
    // (app::PacedLockstepRuntime), and waitFor()/pump() count simulated seconds, so a busy
    // machine slows the cell down instead of changing what a test measures. RealTime: the
    // cell's own threads on the steady clock, as the app runs by default; for tests of the
    // real-time behaviour itself (rates, recording), which measure their own rate.
    enum class Clock { Simulated, RealTime };
    // A factor of at least 1 from the environment variable `name`, else 1: the sanitizer
    // presets set these, as a sanitized build runs several times slower.
    static double scaleFromEnvironment(const char* name);
    // Wall seconds per simulated second on the simulated clock: VGR_SIMULATED_CLOCK_SLOWDOWN
    // (the tsan preset sets it; a sanitized GUI thread is several times slower), else 1.
    static double simulatedClockSlowdown() {
        return scaleFromEnvironment("VGR_SIMULATED_CLOCK_SLOWDOWN");
    }

    // Opens `uri` and shows the window; check ok() and error() afterwards.
    // `needsTruth`: refuse a cell without the simulator's ground truth (a playback has none).
    explicit CellWindowFixture(const std::string& uri, bool needsTruth = true,
                               Clock clock = Clock::RealTime);
    ~CellWindowFixture();

    bool ok() const { return window_ != nullptr; }
    const std::string& error() const { return error_; }

    ui::MainWindow& window() { return *window_; }
    OperatorSession& session() { return cell_->session(); }
    app::CellSession& cellSession() { return *cell_; }
    sim::SimCell& cell() { return *cell_->simCell(); }
    // The window's recorder (Record, Cell → Record…), as the app gives it to the window.
    app::CellRecorder& recorder() { return *recorder_; }
    QSettings& store() { return *store_; }

    // Processes events until `done` holds on the newest snapshot or `timeoutS` passes (on the
    // cell's clock); returns the last snapshot seen (nullptr if none came).
    std::shared_ptr<const SessionSnapshot> waitFor(
        const std::function<bool(const SessionSnapshot&)>& done, double timeoutS);
    // Processes events for `seconds` on the cell's clock.
    void pump(double seconds);
    // The cell's clock now (simulated seconds on the simulated clock, else wall seconds).
    double now() const;

    // Where a base-frame point appears in the current left image, in whole pixels.
    std::optional<QPoint> pixelOf(const Eigen::Vector3d& pointInBase) const;
    // The true position (base frame) of the scene's default tracking target, or of any object.
    Eigen::Vector3d trackTargetInBase() const;
    Eigen::Vector3d objectInBase(const std::string& name) const;
    // The true left-camera position (base frame) now.
    Eigen::Vector3d cameraInBase() const;
    // A base-frame point in the left camera's frame, now (mm).
    Eigen::Vector3d inCameraFrame(const Eigen::Vector3d& pointInBase) const;
    // Where tracking holds its target across the optical axis now (x, mm; the snapshot's).
    double trackingCentreXMm() const;

  private:
    QTemporaryDir settingsDir_;
    std::unique_ptr<QSettings> store_;
    std::unique_ptr<app::CellSession> cell_;
    std::unique_ptr<app::CellRecorder> recorder_;
    std::unique_ptr<ui::MainWindow> window_;
    std::unique_ptr<app::StereoTabBinding> stereoTab_;  // the Stereo tab on the cell's camera
    std::string error_;
    Clock clock_ = Clock::RealTime;
    QElapsedTimer wall_;
};

}  // namespace vgr::test
