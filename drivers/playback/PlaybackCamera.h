#pragma once
// Replays a recording folder written by --record (frames/NNNNNN.pcd + .png, session.json) as a
// camera, at the recorded frame rate times the speed, looping; with a transport (play, pause,
// step, seek, speed). Frames are read on the driver's own thread; a damaged frame is reported
// (its file and what is wrong) and skipped for the next good one in the direction of travel.

#include "core/recording/PlaybackTransport.h"
#include "drivers/Camera.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace vgr {

class PlaybackCamera final : public Camera, public PlaybackTransport {
  public:
    // Reads session.json and lists the frames; fails with a message naming what is missing.
    static Result<std::shared_ptr<PlaybackCamera>> open(const std::string& dir);
    ~PlaybackCamera() override;

    Status start() override;
    void stop() override;
    bool running() const override { return running_; }
    Intrinsics intrinsics() const override { return intrinsics_; }
    FrameMailbox& frames() override { return frames_; }
    std::string describe() const override;
    void setErrorHandler(ErrorHandler handler) override;

    void play() override;
    void pause() override;
    void step(int frames) override;
    void seek(std::size_t index) override;
    void setSpeed(double speed) override;
    PlaybackState playbackState() const override;

    std::size_t frameCount() const { return framePaths_.size(); }
    // Frame `index`'s files without their extension (DIR/frames/NNNNNN).
    const std::string& framePath(std::size_t index) const { return framePaths_.at(index); }
    // Reads frame `index` (0-based) from disk; used by the playback thread and by tests.
    Result<Frame> readFrame(std::size_t index) const;

  private:
    PlaybackCamera() = default;
    void run();
    void reportError(const std::string& message);
    // The next frame to show and whether the loop then waits a period, or nothing to do.
    struct Next {
        std::size_t index;
        int direction;
        bool paced;
    };
    std::optional<Next> nextFrame(std::unique_lock<std::mutex>& lock);

    std::string dir_;
    Intrinsics intrinsics_;
    double fps_ = 30.0;
    std::vector<std::string> framePaths_;  // without extension
    FrameMailbox frames_;
    std::atomic<bool> running_{false};
    std::atomic<bool> stopRequested_{false};
    std::thread thread_;
    std::mutex handlerMutex_;
    ErrorHandler errorHandler_;

    mutable std::mutex transportMutex_;
    std::condition_variable transportChanged_;
    PlaybackState state_;  // index: the frame shown last
    bool shownAny_ = false;
    std::optional<std::size_t> pendingSeek_;
    int pendingStep_ = 0;
};

}  // namespace vgr
