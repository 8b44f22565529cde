#include "core/recording/LiveRecorder.h"

#include <cstdio>
#include <filesystem>

namespace vgr {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::uint64_t sizeOf(const fs::path& p) {
    std::error_code ec;
    const auto n = fs::file_size(p, ec);
    return ec ? 0 : static_cast<std::uint64_t>(n);
}

std::string megabytes(std::uint64_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f MB", static_cast<double>(bytes) / 1e6);
    return text;
}

}  // namespace

LiveRecorder::LiveRecorder(const Mailbox<Frame>& frames, Settings settings, std::uint64_t take)
    : frames_(frames), settings_(std::move(settings)) {
    progress_.take = take;
    progress_.dir = settings_.dir;
}

LiveRecorder::~LiveRecorder() { stop(); }

Status LiveRecorder::start() {
    if (Status s = writer_.open(settings_.dir, settings_.sessionJson(0, 0.0, false)); !s) {
        std::lock_guard lock(progressMutex_);
        progress_.stoppedBecause = s.message();
        return s;
    }
    {
        std::lock_guard lock(progressMutex_);
        started_ = Clock::now();
        progress_.active = true;
        progress_.bytes = sizeOf(fs::path(settings_.dir) / "session.json");
    }
    thread_ = std::thread([this] { run(); });
    return Status::success();
}

void LiveRecorder::stop() {
    stopRequested_ = true;
    // The loop wakes at least every 100 ms; a frame in flight takes a few tens of ms to write.
    if (thread_.joinable()) thread_.join();
}

RecordingProgress LiveRecorder::progress() const {
    std::lock_guard lock(progressMutex_);
    RecordingProgress p = progress_;
    if (p.active) p.elapsedS = std::chrono::duration<double>(Clock::now() - started_).count();
    return p;
}

void LiveRecorder::run() {
    // Frames from before the start are not part of the recording.
    std::uint64_t seen = frames_.latestWithVersion().second;
    while (!stopRequested_) {
        const auto [frame, version] = frames_.waitNewer(seen, std::chrono::milliseconds(100));
        if (!frame || version == seen) {
            if (version == seen) std::this_thread::sleep_for(std::chrono::milliseconds(5));
            continue;
        }
        const int skipped = static_cast<int>(version - seen - 1);
        seen = version;
        // Stop before the disk is full: the next frame and the closing session.json must fit.
        const std::uint64_t frameBytes = frame->cloud.total() * frame->cloud.elemSize() +
                                         2 * frame->left.total() + 2 * frame->right.total();
        std::error_code ec;
        const fs::space_info space = fs::space(settings_.dir, ec);
        if (!ec && space.available < settings_.keepFreeBytes + frameBytes) {
            finish(settings_.dir + ": the disk is nearly full (" + megabytes(space.available) +
                   " free; " + megabytes(settings_.keepFreeBytes) +
                   " are kept free): recording stopped");
            return;
        }
        if (Status s = writeOne(*frame); !s) {
            finish(s.message());
            return;
        }
        std::lock_guard lock(progressMutex_);
        if (progress_.frames > 1) progress_.framesSkipped += skipped;
    }
    finish({});
}

Status LiveRecorder::writeOne(const Frame& frame) {
    if (Status s = writer_.writeFrame(frame); !s) return s;
    const std::string line = settings_.telemetryLine ? settings_.telemetryLine(frame) : "";
    if (!line.empty())
        if (Status s = writer_.appendTelemetry(line); !s) return s;
    char name[32];
    std::snprintf(name, sizeof name, "%06llu", static_cast<unsigned long long>(frame.sequence));
    const fs::path base = fs::path(settings_.dir) / "frames" / name;
    const std::uint64_t bytes = sizeOf(base.string() + ".pcd") + sizeOf(base.string() + ".png") +
                                sizeOf(base.string() + "_right.png") + line.size() + 1;
    if (firstFrameS_ < 0.0) firstFrameS_ = frame.timestampS;
    lastFrameS_ = frame.timestampS;
    std::lock_guard lock(progressMutex_);
    ++progress_.frames;
    progress_.bytes += bytes;
    return Status::success();
}

void LiveRecorder::finish(const std::string& why) {
    if (closed_) return;
    closed_ = true;
    const int frames = writer_.framesWritten();
    const double fps = frames > 1 && lastFrameS_ > firstFrameS_
                           ? (frames - 1) / (lastFrameS_ - firstFrameS_)
                           : 0.0;
    std::string problem = why;
    if (Status s = writer_.close(settings_.sessionJson(frames, fps, true)); !s)
        problem += (problem.empty() ? "" : "; ") + s.message();
    std::lock_guard lock(progressMutex_);
    progress_.elapsedS = std::chrono::duration<double>(Clock::now() - started_).count();
    progress_.active = false;
    progress_.stoppedBecause = problem;
}

}  // namespace vgr
