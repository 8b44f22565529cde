#pragma once
// The optional face of a camera that runs a stereo matcher (the stereo camera, the simulated
// camera with "depth": "matched"): Camera::stereoMatching() gives it, nullptr for a camera
// without one. Every call leaves a message for the camera's matching thread and returns at
// once (core/stereo/StereoMatcherControls.h), so the tracker and the GUI never wait on a match.

#include "core/common/Status.h"
#include "core/stereo/StereoMatcherControls.h"
#include "core/stereo/StereoPipeline.h"

#include <memory>
#include <optional>

namespace vgr {

class StereoMatching {
  public:
    virtual ~StereoMatching() = default;

    // Where the tracker expects its target next: matched at full quality, the rest of the frame
    // at a lower resolution. nullopt: the whole frame at full quality.
    virtual void setStereoFocus(std::optional<stereo::StereoFocus> focus) = 0;
    // Other matcher settings from the next pair on; refused (the message names the field)
    // when OpenCV would reject them, and then the running settings stay.
    virtual Status setMatcherSettings(const stereo::StereoMatcherSettings& settings) = 0;
    virtual stereo::StereoMatcherSettings matcherSettings() const = 0;
    // The newest matched frame's disparity and figures (nullptr before the first): a shared
    // immutable snapshot, for the operator's view.
    virtual std::shared_ptr<const stereo::StereoView> newestStereoView() const = 0;
    // The time between two frames, for the focus's one-frame prediction.
    virtual double frameIntervalS() const = 0;
};

}  // namespace vgr
