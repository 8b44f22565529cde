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
//
// Focused matching (StereoMatching): the tracker's predicted region and disparity band are
// matched at full quality every frame, the full frame at 1/4 resolution for re-acquisition
// and the operator's view; without a focus the full frame at full quality. Focus and matcher
// settings are messages the worker picks up before its next pair.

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

class StereoCamera final : public Camera, public StereoMatching {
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
    StereoMatching* stereoMatching() override { return this; }

    void setStereoFocus(std::optional<StereoFocus> focus) override;
    Status setMatcherSettings(const StereoMatcherSettings& settings) override;
    StereoMatcherSettings matcherSettings() const override;
    double frameIntervalS() const override;
    std::shared_ptr<const StereoView> newestStereoView() const override;

    StereoCameraHealth health() const;

    struct Shared;  // what the worker and the facade share (StereoCamera.cpp)

  private:
    explicit StereoCamera(std::shared_ptr<Shared> shared) : shared_(std::move(shared)) {}
    std::shared_ptr<Shared> shared_;
    std::thread worker_;
};

}  // namespace vgr::stereo
