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
        return Result<Frame>::failure(base + ": image and cloud sizes differ");
    if (fs::exists(base + "_right.png"))
        f.right = cv::imread(base + "_right.png", cv::IMREAD_GRAYSCALE);
    return f;
}

Status PlaybackCamera::start() {
    if (running_) return Status::success();
    stopRequested_ = false;
    running_ = true;
    thread_ = std::thread([this] { run(); });
    return Status::success();
}

void PlaybackCamera::stop() {
    stopRequested_ = true;
    if (thread_.joinable()) thread_.join();  // the loop checks the flag at least every period
    running_ = false;
}

void PlaybackCamera::run() {
    using Clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration<double>(1.0 / fps_);
    auto next = Clock::now();
    std::size_t index = 0;
    std::uint64_t sequence = 0;
    const auto t0 = Clock::now();
    while (!stopRequested_) {
        auto frame = readFrame(index);
        if (!frame) {
            reportError(frame.error());
            break;
        }
        frame->sequence = ++sequence;  // keeps increasing across loops
        frame->timestampS = std::chrono::duration<double>(Clock::now() - t0).count();
        frames_.publish(std::make_shared<const Frame>(std::move(frame).value()));
        index = (index + 1) % framePaths_.size();
        next += std::chrono::duration_cast<Clock::duration>(period);
        std::this_thread::sleep_until(next);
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
