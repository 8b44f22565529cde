#pragma once
// Records a live camera into a folder (RecordingWriter's layout, which --record writes and
// playback reads) on a thread of its own: it takes each newest frame from the camera's mailbox,
// writes it and one telemetry line, and never holds up the camera, perception or the control
// loop (a frame published while one is being written is skipped, and counted). It stops on
// request, when a write fails, or before the disk is full (it keeps `keepFreeBytes` free, so
// the closing session.json still fits); the recording is closed cleanly in every case.

#include "core/camera/Frame.h"
#include "core/recording/RecordingWriter.h"
#include "core/recording/SessionRecorder.h"
#include "core/runtime/Mailbox.h"

#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

namespace vgr {

class LiveRecorder {
  public:
    struct Settings {
        std::string dir;
        // session.json for `frames` written, at open (complete false) and at close (true);
        // `fps` is the rate the frames came at (0 while unknown).
        std::function<std::string(int frames, double fps, bool complete)> sessionJson;
        // The telemetry line of a frame just written (called on the recorder's thread).
        std::function<std::string(const Frame&)> telemetryLine;
        std::uint64_t keepFreeBytes = 256ull << 20;
    };

    LiveRecorder(const Mailbox<Frame>& frames, Settings settings, std::uint64_t take);
    ~LiveRecorder();  // stops
    LiveRecorder(const LiveRecorder&) = delete;
    LiveRecorder& operator=(const LiveRecorder&) = delete;

    Status start();  // opens the folder and starts the thread
    // Returns at once: the thread finishes the frame in flight, closes session.json and ends
    // (progress().active turns false then).
    void requestStop() { stopRequested_ = true; }
    void stop();  // requestStop, then waits for the thread (bounded: one frame's write)
    RecordingProgress progress() const;

  private:
    void run();
    void finish(const std::string& why);
    Status writeOne(const Frame& frame);

    const Mailbox<Frame>& frames_;
    Settings settings_;
    RecordingWriter writer_;
    std::thread thread_;
    std::atomic<bool> stopRequested_{false};
    mutable std::mutex progressMutex_;
    RecordingProgress progress_;
    std::chrono::steady_clock::time_point started_;
    double firstFrameS_ = -1.0, lastFrameS_ = -1.0;
    bool closed_ = false;
};

}  // namespace vgr
