#pragma once
// The stereo camera driver: a facade the runtime calls, and a worker thread that owns the
// capture and the stereo pipeline (rectification computed once; remap, matcher, reprojection
// per frame) and publishes each frame with its organized cloud and its capture time.
//
// Faults: a device missing or busy at start is refused by start(). Later, a frame that does not
// come (dropped, unplugged), a frame of the wrong size or a pair the pipeline refuses publishes
// nothing, so the runtime's watchdog holds and then stops the loops; the error handler hears of
// it once per incident. A source that delivers nothing for frameTimeoutS is closed and opened
// again every reopenIntervalS; when it delivers again, the handler hears that too.
// stop() waits for the worker at most kStopWaitS; a worker stuck inside the capture (a hung
// device) is left to finish on its own with everything it uses.

#include "drivers/Camera.h"
#include "drivers/stereo/StereoCameraSettings.h"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace vgr::stereo {

struct StereoCameraHealth {
    bool delivering = false;
    std::uint64_t framesDelivered = 0;
    std::uint64_t failedGrabs = 0;
    std::uint64_t reopenAttempts = 0;
    double lastStereoMs = 0.0;  // the stereo step (remap, match, reproject) of the newest frame
    std::string lastProblem;
};

class StereoCamera final : public Camera {
  public:
    static constexpr double kStopWaitS = 2.0;

    // Reads the calibration (or takes the rectified pinhole) and checks the matcher settings;
    // refuses a source with neither calibration nor "rectified". `clock` stamps the frames
    // (the runtime's clock, seconds).
    static Result<std::shared_ptr<StereoCamera>> create(const StereoCameraSettings& settings,
                                                        std::function<double()> clock);
    ~StereoCamera() override;

    Status start() override;
    void stop() override;
    bool running() const override;
    Intrinsics intrinsics() const override;
    FrameMailbox& frames() override;
    std::string describe() const override;
    void setErrorHandler(ErrorHandler handler) override;

    StereoCameraHealth health() const;

    struct Shared;  // what the worker and the facade share (StereoCamera.cpp)

  private:
    explicit StereoCamera(std::shared_ptr<Shared> shared) : shared_(std::move(shared)) {}
    std::shared_ptr<Shared> shared_;
    std::thread worker_;
};

}  // namespace vgr::stereo
