#include "drivers/playback/PlaybackCamera.h"

#include "core/common/JsonReader.h"
#include "core/recording/PcdFile.h"
#include "core/recording/RecordingSessionFile.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace vgr {

namespace fs = std::filesystem;

Result<std::shared_ptr<PlaybackCamera>> PlaybackCamera::open(const std::string& dir) {
    using R = Result<std::shared_ptr<PlaybackCamera>>;
    const fs::path sessionPath = fs::path(dir) / "session.json";
    std::error_code exists;
    if (!fs::is_regular_file(sessionPath, exists))
        return R::failure(sessionPath.string() + ": cannot open (is this a recording?)");
    auto text = readTextFile(sessionPath.string(), "recording session");
    if (!text) return R::failure(text.error());
    auto recorded = parseRecordedCamera(text.value(), sessionPath.string());
    if (!recorded) return R::failure(recorded.error());
    auto camera = std::shared_ptr<PlaybackCamera>(new PlaybackCamera);
    camera->dir_ = dir;
    camera->intrinsics_ = recorded.value().intrinsics;
    camera->fps_ = recorded.value().fps;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(fs::path(dir) / "frames", ec)) {
        if (entry.path().extension() == ".pcd")
            camera->framePaths_.push_back(
                (entry.path().parent_path() / entry.path().stem()).string());
    }
    if (ec) return R::failure(dir + "/frames: " + ec.message());
    if (camera->framePaths_.empty()) return R::failure(dir + "/frames: no .pcd frames");
    std::sort(camera->framePaths_.begin(), camera->framePaths_.end());
    return camera;
}

PlaybackCamera::~PlaybackCamera() { stop(); }

Result<Frame> PlaybackCamera::readFrame(std::size_t index) const {
    if (index >= framePaths_.size())
        return Result<Frame>::failure("playback: frame " + std::to_string(index) + " of " +
                                      std::to_string(framePaths_.size()) + " does not exist");
    const std::string& base = framePaths_[index];
    auto cloud = readOrganizedPcd(base + ".pcd");
    if (!cloud) return Result<Frame>::failure(cloud.error());
    Frame f;
    f.sequence = index + 1;
    f.timestampS = static_cast<double>(index) / fps_;
    f.cloud = cloud.value();
    f.left = cv::imread(base + ".png", cv::IMREAD_GRAYSCALE);
    if (f.left.empty()) return Result<Frame>::failure(base + ".png: missing or unreadable");
    if (f.left.size() != f.cloud.size())
        return Result<Frame>::failure(base + ".png: the image is " + std::to_string(f.left.cols) +
                                      "x" + std::to_string(f.left.rows) + " but the cloud " +
                                      std::to_string(f.cloud.cols) + "x" +
                                      std::to_string(f.cloud.rows));
    if (f.cloud.cols != intrinsics_.width || f.cloud.rows != intrinsics_.height)
        return Result<Frame>::failure(
            base + ".pcd: the cloud is " + std::to_string(f.cloud.cols) + "x" +
            std::to_string(f.cloud.rows) + ", but session.json's camera is " +
            std::to_string(intrinsics_.width) + "x" + std::to_string(intrinsics_.height));
    if (fs::exists(base + "_right.png"))
        f.right = cv::imread(base + "_right.png", cv::IMREAD_GRAYSCALE);
    return f;
}

Status PlaybackCamera::start() {
    if (running_) return Status::success();
    stopRequested_ = false;
    running_ = true;
    {
        std::lock_guard lock(transportMutex_);
        state_.count = framePaths_.size();
    }
    thread_ = std::thread([this] { run(); });
    return Status::success();
}

void PlaybackCamera::stop() {
    {
        std::lock_guard lock(transportMutex_);
        stopRequested_ = true;
    }
    transportChanged_.notify_all();
    if (thread_.joinable()) thread_.join();  // the loop waits at most one period
    running_ = false;
}

void PlaybackCamera::play() {
    {
        std::lock_guard lock(transportMutex_);
        state_.playing = true;
    }
    transportChanged_.notify_all();
}

void PlaybackCamera::pause() {
    std::lock_guard lock(transportMutex_);
    state_.playing = false;
}

void PlaybackCamera::step(int frames) {
    {
        std::lock_guard lock(transportMutex_);
        state_.playing = false;
        pendingStep_ += frames;
    }
    transportChanged_.notify_all();
}

void PlaybackCamera::seek(std::size_t index) {
    {
        std::lock_guard lock(transportMutex_);
        pendingSeek_ = std::min(index, framePaths_.size() - 1);
        pendingStep_ = 0;
    }
    transportChanged_.notify_all();
}

void PlaybackCamera::setSpeed(double speed) {
    std::lock_guard lock(transportMutex_);
    state_.speed = speed <= 0.0 ? 0.0 : std::clamp(speed, 0.25, 4.0);
}

PlaybackState PlaybackCamera::playbackState() const {
    std::lock_guard lock(transportMutex_);
    PlaybackState s = state_;
    s.count = framePaths_.size();
    return s;
}

// Called with the transport lock held: a seek or a step first, else the next frame while
// playing; waits (bounded) while paused with nothing asked.
std::optional<PlaybackCamera::Next> PlaybackCamera::nextFrame(std::unique_lock<std::mutex>& lock) {
    const auto count = static_cast<long>(framePaths_.size());
    transportChanged_.wait_for(lock, std::chrono::milliseconds(50), [&] {
        return stopRequested_ || state_.playing || pendingSeek_ || pendingStep_ != 0;
    });
    if (stopRequested_) return std::nullopt;
    if (pendingSeek_) {
        const std::size_t index = *pendingSeek_;
        pendingSeek_.reset();
        return Next{index, +1, false};
    }
    if (pendingStep_ != 0) {
        const long target =
            std::clamp(static_cast<long>(state_.index) + pendingStep_, 0L, count - 1);
        const int direction = pendingStep_ > 0 ? +1 : -1;
        pendingStep_ = 0;
        return Next{static_cast<std::size_t>(target), direction, false};
    }
    if (!state_.playing) return std::nullopt;
    const std::size_t index = shownAny_ ? (state_.index + 1) % framePaths_.size() : 0;
    return Next{index, +1, true};
}

void PlaybackCamera::run() {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto next = Clock::now();
    std::uint64_t sequence = 0;
    const std::size_t count = framePaths_.size();
    while (!stopRequested_) {
        std::optional<Next> want;
        double speed = 1.0;
        {
            std::unique_lock lock(transportMutex_);
            want = nextFrame(lock);
            speed = state_.speed;
        }
        if (!want) {
            next = Clock::now();  // paused: playing again starts at once, without a burst
            continue;
        }
        // A damaged frame is reported and skipped for the next good one in the direction of
        // travel; a recording with no good frame at all pauses.
        std::size_t index = want->index;
        std::optional<Frame> frame;
        for (std::size_t tries = 0; tries < count && !stopRequested_; ++tries) {
            auto read = readFrame(index);
            if (read) {
                frame = std::move(read).value();
                break;
            }
            reportError(read.error());
            {
                std::lock_guard lock(transportMutex_);
                ++state_.damagedFrames;
                state_.lastProblem = read.error();
            }
            index = (index + count + static_cast<std::size_t>(want->direction)) % count;
        }
        if (!frame) {
            std::lock_guard lock(transportMutex_);
            state_.playing = false;
            continue;
        }
        frame->sequence = ++sequence;  // keeps increasing across loops, steps and seeks
        frame->timestampS = std::chrono::duration<double>(Clock::now() - t0).count();
        frames_.publish(std::make_shared<const Frame>(std::move(*frame)));
        {
            std::lock_guard lock(transportMutex_);
            state_.index = index;
            state_.frameFile = fs::path(framePaths_[index]).filename().string() + ".pcd";
            ++state_.framesPublished;
            shownAny_ = true;
        }
        if (!want->paced || speed <= 0.0) {
            next = Clock::now();
            continue;
        }
        next += std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(1.0 / (fps_ * speed)));
        // Wake early for a pause, a step or a seek; a slow read does not build up a burst.
        if (next < Clock::now()) next = Clock::now();
        std::unique_lock lock(transportMutex_);
        transportChanged_.wait_until(
            lock, next, [&] { return stopRequested_ || pendingSeek_ || pendingStep_ != 0; });
    }
    running_ = false;
}

void PlaybackCamera::reportError(const std::string& message) {
    std::lock_guard lock(handlerMutex_);
    if (errorHandler_) errorHandler_(message);
}

void PlaybackCamera::setErrorHandler(ErrorHandler handler) {
    std::lock_guard lock(handlerMutex_);
    errorHandler_ = std::move(handler);
}

std::string PlaybackCamera::describe() const {
    return "playback of " + dir_ + " (" + std::to_string(framePaths_.size()) + " frames)";
}

}  // namespace vgr
