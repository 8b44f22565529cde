#pragma once
// The transport of a recording played as a camera: play, pause, step, seek and speed, and what
// is shown now. The playback driver implements it; the window's transport bar drives it and
// reads its state on the refresh timer. Every call returns at once (the playback thread acts).

#include <cstddef>
#include <cstdint>
#include <string>

namespace vgr {

struct PlaybackState {
    std::size_t index = 0;  // of the frame shown last (0-based)
    std::size_t count = 0;
    bool playing = true;
    double speed = 1.0;               // times the recorded rate; 0: as fast as frames can be read
    std::string frameFile;            // the shown frame's file name (NNNNNN.pcd)
    std::uint64_t damagedFrames = 0;  // damaged frames met so far (each time it is met)
    std::string lastProblem;          // FILE: what is wrong with the last damaged frame
    std::uint64_t framesPublished = 0;
};

class PlaybackTransport {
  public:
    virtual ~PlaybackTransport() = default;
    virtual void play() = 0;
    virtual void pause() = 0;
    // Pauses, then shows the frame `frames` away (negative: back), within the recording.
    virtual void step(int frames) = 0;
    virtual void seek(std::size_t index) = 0;  // keeps playing or paused
    virtual void setSpeed(double speed) = 0;   // 0.25 to 4, or 0 for as fast as possible
    virtual PlaybackState playbackState() const = 0;
};

}  // namespace vgr
