#pragma once
// A camera driver: delivers the newest stereo frame with its organized cloud. Implementations
// never throw across this interface; failures come back as Status or through the error handler.

#include "core/camera/Frame.h"
#include "core/common/Status.h"
#include "core/runtime/Mailbox.h"
#include "drivers/StereoMatching.h"

#include <cstddef>
#include <functional>
#include <string>

namespace vgr {

// A camera's frames: the newest wins for every reader, and the last kKeptFrames stay for the
// tracker, which takes each in turn (Mailbox::waitNext). A tracker held up for a moment then
// catches up on the frames it missed, a millisecond of perception each, instead of losing them;
// a longer stall loses the oldest. The stalls the soak runs measured were the tracker not woken
// for up to 113 ms while the camera went on (the CPU taken from under the whole system for that
// long; the control thread's tick was as late); 5 frames are 167 ms at 30 fps.
constexpr std::size_t kKeptFrames = 5;
class FrameMailbox : public Mailbox<Frame> {
  public:
    FrameMailbox() : Mailbox<Frame>(kKeptFrames) {}
};
using ErrorHandler = std::function<void(const std::string& message)>;

class Camera {
  public:
    virtual ~Camera() = default;

    virtual Status start() = 0;  // begins delivering frames into frames()
    virtual void stop() = 0;     // bounded: returns once the capture thread has ended
    virtual bool running() const = 0;
    virtual Intrinsics intrinsics() const = 0;
    virtual FrameMailbox& frames() = 0;  // newest frame wins; a few kept (FrameMailbox)
    virtual std::string describe() const = 0;
    // Called from the driver's thread, once per incident, with a message for the operator.
    virtual void setErrorHandler(ErrorHandler handler) = 0;
    // The camera's stereo matcher (drivers/StereoMatching.h); nullptr when its depth comes
    // from elsewhere (the ray-cast simulator, a recording).
    virtual StereoMatching* stereoMatching() { return nullptr; }
};

}  // namespace vgr
