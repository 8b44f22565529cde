#pragma once
// A camera driver: delivers the newest stereo frame with its organized cloud. Implementations
// never throw across this interface; failures come back as Status or through the error handler.

#include "core/camera/Frame.h"
#include "core/common/Status.h"
#include "core/runtime/Mailbox.h"
#include "drivers/StereoMatching.h"

#include <functional>
#include <string>

namespace vgr {

using FrameMailbox = Mailbox<Frame>;
using ErrorHandler = std::function<void(const std::string& message)>;

class Camera {
  public:
    virtual ~Camera() = default;

    virtual Status start() = 0;  // begins delivering frames into frames()
    virtual void stop() = 0;     // bounded: returns once the capture thread has ended
    virtual bool running() const = 0;
    virtual Intrinsics intrinsics() const = 0;
    virtual FrameMailbox& frames() = 0;  // newest frame wins; never a queue
    virtual std::string describe() const = 0;
    // Called from the driver's thread, once per incident, with a message for the operator.
    virtual void setErrorHandler(ErrorHandler handler) = 0;
    // The camera's stereo matcher (drivers/StereoMatching.h); nullptr when its depth comes
    // from elsewhere (the ray-cast simulator, a recording).
    virtual StereoMatching* stereoMatching() { return nullptr; }
};

}  // namespace vgr
