#include "drivers/stereo/StereoCamera.h"

#include "core/calibration/StereoCalibrationFile.h"
#include "core/stereo/StereoMatcherControls.h"
#include "core/stereo/StereoPipeline.h"
#include "drivers/stereo/StereoCapture.h"

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace vgr::stereo {

namespace {

using Clock = std::chrono::steady_clock;

std::chrono::steady_clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

struct StereoCamera::Shared {
    StereoCameraSettings settings;
    std::function<double()> clock;
    std::unique_ptr<StereoPipeline> pipeline;         // the worker's once started
    std::unique_ptr<StereoCapture> capture;           // the worker's once started
    Intrinsics intrinsics;                            // fixed before the worker starts
    std::unique_ptr<StereoMatcherControls> controls;  // made with the pipeline
    FrameMailbox frames;

    std::atomic<bool> stopRequested{false};
    std::atomic<bool> running{false};
    std::mutex doneMutex;
    std::condition_variable doneChanged;
    bool done = true;

    mutable std::mutex healthMutex;
    StereoCameraHealth health;
    std::mutex handlerMutex;
    ErrorHandler handler;

    void report(const std::string& message) {
        std::lock_guard lock(handlerMutex);
        if (handler) handler(settings.describeSource() + ": " + message);
    }
    void run();
};

Result<std::shared_ptr<StereoCamera>> StereoCamera::create(const StereoCameraSettings& settings,
                                                           std::function<double()> clock) {
    using R = Result<std::shared_ptr<StereoCamera>>;
    auto shared = std::make_shared<Shared>();
    shared->settings = settings;
    shared->clock = std::move(clock);
    if (Status s = validate(settings.matcher); !s)
        return R::failure("stereo matcher: " + s.message());
    if (!settings.calibrationFile.empty()) {
        auto calibration = calib::readStereoCalibration(settings.calibrationFile);
        if (!calibration) return R::failure(calibration.error());
        auto rectification = StereoRectification::fromCalibration(calibration.value());
        if (!rectification)
            return R::failure(settings.calibrationFile + ": " + rectification.error());
        const cv::Size size = rectification->imageSize();
        if (settings.width > 0 && (size.width != settings.width || size.height != settings.height))
            return R::failure(settings.calibrationFile + ": calibrated for " +
                              std::to_string(size.width) + "x" + std::to_string(size.height) +
                              ", the camera is asked for " + std::to_string(settings.width) + "x" +
                              std::to_string(settings.height));
        shared->settings.width = size.width;
        shared->settings.height = size.height;
        auto pipeline = StereoPipeline::create(std::move(rectification).value(), settings.matcher);
        if (!pipeline) return R::failure(pipeline.error());
        shared->pipeline = std::move(pipeline).value();
    } else if (settings.rectified) {
        if (settings.width <= 0)
            return R::failure("an already rectified source needs its image size (size=WxH)");
        Intrinsics k = *settings.rectified;
        k.width = settings.width;
        k.height = settings.height;
        auto pipeline =
            StereoPipeline::create(StereoRectification::alreadyRectified(k), settings.matcher);
        if (!pipeline) return R::failure(pipeline.error());
        shared->pipeline = std::move(pipeline).value();
    } else {
        return R::failure(
            "no calibration: give the stereo calibration file (calibration=FILE, or the cell "
            "file's \"calibration\"), or mark a source whose images are already rectified "
            "(rectified=FOCAL_PX,CX,CY,BASELINE_MM)");
    }
    shared->intrinsics = shared->pipeline->intrinsics();
    shared->controls = std::make_unique<StereoMatcherControls>(shared->pipeline->settings());
    return std::shared_ptr<StereoCamera>(new StereoCamera(std::move(shared)));
}

StereoCamera::~StereoCamera() { stop(); }

Status StereoCamera::start() {
    if (shared_->running) return Status::success();
    if (worker_.joinable()) return Status::failure("the previous capture has not ended yet");
    auto capture = StereoCapture::open(shared_->settings);
    if (!capture) return Status::failure(capture.error());
    shared_->capture = std::move(capture).value();
    shared_->stopRequested = false;
    shared_->running = true;
    {
        std::lock_guard lock(shared_->doneMutex);
        shared_->done = false;
    }
    // The worker holds the shared state itself, so a worker left behind by stop() still has it.
    worker_ = std::thread([shared = shared_] {
        shared->run();
        shared->running = false;
        std::lock_guard lock(shared->doneMutex);
        shared->done = true;
        shared->doneChanged.notify_all();
    });
    return Status::success();
}

void StereoCamera::stop() {
    shared_->stopRequested = true;
    if (!worker_.joinable()) return;
    std::unique_lock lock(shared_->doneMutex);
    const bool ended =
        shared_->doneChanged.wait_for(lock, seconds(kStopWaitS), [&] { return shared_->done; });
    lock.unlock();
    if (ended)
        worker_.join();
    else
        worker_.detach();  // stuck in the device: it ends when the device answers
}

bool StereoCamera::running() const { return shared_->running; }
Intrinsics StereoCamera::intrinsics() const { return shared_->intrinsics; }
FrameMailbox& StereoCamera::frames() { return shared_->frames; }

std::string StereoCamera::describe() const {
    const auto& s = shared_->settings;
    return s.describeSource() + ", " + std::to_string(s.width) + "x" + std::to_string(s.height) +
           ", " + toString(s.matcher.algorithm) + " " + std::to_string(s.matcher.numDisparities) +
           " disparities";
}

void StereoCamera::setErrorHandler(ErrorHandler handler) {
    std::lock_guard lock(shared_->handlerMutex);
    shared_->handler = std::move(handler);
}

void StereoCamera::setStereoFocus(std::optional<StereoFocus> focus) {
    shared_->controls->setFocus(focus);
}

Status StereoCamera::setMatcherSettings(const StereoMatcherSettings& settings) {
    return shared_->controls->requestSettings(settings);
}

StereoMatcherSettings StereoCamera::matcherSettings() const {
    return shared_->controls->settings();
}

double StereoCamera::frameIntervalS() const {
    const double fps = shared_->settings.fps;
    return fps > 0.0 ? 1.0 / fps : 1.0 / 30.0;
}

std::shared_ptr<const StereoView> StereoCamera::newestStereoView() const {
    return shared_->controls->newestView();
}

StereoCameraHealth StereoCamera::health() const {
    std::lock_guard lock(shared_->healthMutex);
    return shared_->health;
}

void StereoCamera::Shared::run() {
    const bool files = settings.kind == StereoSourceKind::Files;
    const auto period = seconds(settings.fps > 0.0 ? 1.0 / settings.fps : 0.0);
    auto next = Clock::now();
    auto lastPair = Clock::now();
    auto lastReopen = Clock::now();
    bool incidentOpen = false;
    std::uint64_t sequence = 0;
    cv::Mat left, right;
    StereoResult result;
    const auto setHealth = [&](auto&& change) {
        std::lock_guard lock(healthMutex);
        change(health);
    };
    while (!stopRequested) {
        if (!capture) {
            // Closed after an outage: opened again every reopenIntervalS.
            if (Clock::now() - lastReopen < seconds(settings.reopenIntervalS)) {
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
                continue;
            }
            lastReopen = Clock::now();
            setHealth([](StereoCameraHealth& h) { ++h.reopenAttempts; });
            auto opened = StereoCapture::open(settings);
            if (!opened) continue;
            capture = std::move(opened).value();
            lastPair = Clock::now();
            next = Clock::now();
        }
        std::string problem;
        const double captureS = clock();
        auto grabbed = capture->grab(left, right, problem);
        if (grabbed == StereoCapture::Grab::EndOfFiles) {
            if (!settings.loop) {
                report("the image sequences ended; no more frames");
                break;
            }
            if (capture->rewind()) continue;
            // The files are gone (a disk unmounted, a folder moved): an outage like a device's.
            problem = "the image files cannot be read again from the start";
            grabbed = StereoCapture::Grab::Failed;
            lastPair = Clock::now() - seconds(settings.frameTimeoutS) - seconds(1.0);
        }
        if (grabbed == StereoCapture::Grab::Pair) {
            if (Status s = pipeline->checkPair(left, right); !s) {
                problem = s.message() + " (the calibration's size)";
                grabbed = StereoCapture::Grab::Failed;
            }
        }
        if (grabbed == StereoCapture::Grab::Failed) {
            setHealth([&](StereoCameraHealth& h) {
                ++h.failedGrabs;
                h.delivering = false;
                h.lastProblem = problem;
            });
            if (!incidentOpen) {
                report(problem + "; no frames are published, so the loops hold and stop");
                incidentOpen = true;
            }
            if (Clock::now() - lastPair > seconds(settings.frameTimeoutS)) {
                capture.reset();  // closed; reopened every reopenIntervalS
                lastReopen = Clock::now();
            } else if (files) {
                std::this_thread::sleep_until(next += period);
            } else {
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            }
            continue;
        }
        lastPair = Clock::now();
        Frame frame;
        frame.sequence = ++sequence;
        frame.timestampS = captureS;
        // The pair was checked above.
        (void)controls->runStereoStep(*pipeline, left, right, result, frame);
        frame.left = result.left.data == left.data ? left : result.left.clone();
        frame.right = result.right.data == right.data ? right : result.right.clone();
        frames.publish(std::make_shared<const Frame>(std::move(frame)));
        if (incidentOpen) {
            report("frames again");
            incidentOpen = false;
        }
        setHealth([&](StereoCameraHealth& h) {
            ++h.framesDelivered;
            h.delivering = true;
            h.lastStereoMs = result.timing.totalMs();
        });
        if (files) {
            next += period;
            std::this_thread::sleep_until(next);
        }
    }
}

}  // namespace vgr::stereo
