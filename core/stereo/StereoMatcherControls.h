#pragma once
// What other threads ask of the thread that runs a stereo pipeline, and what they may look at:
// where to match at full quality next (the tracker's focus) and other matcher settings (the
// operator's) are messages, left under a short lock and picked up by the matching thread before
// its next pair, so no one waits for a match; the newest frame's disparity and step figures
// (StereoView) are an immutable snapshot swapped in under the same lock. One place for the
// simulated matching camera and the real stereo camera, which run the same step.

#include "core/camera/Frame.h"
#include "core/stereo/StereoPipeline.h"

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>

namespace vgr::stereo {

// The newest matched frame as the operator's view shows it.
struct StereoView {
    std::uint64_t frameSequence = 0;  // the Frame it belongs to
    double timestampS = 0.0;
    // The stereo steps this matcher has run, and when this one ended (steady clock, seconds):
    // the rate at which it matches, whatever the frames' own clock (a simulated one).
    std::uint64_t stepsRun = 0;
    double steadyS = 0.0;
    cv::Mat disparity;  // CV_32F, pixels, 0 where unmatched (its own buffer)
    StereoTiming timing;
    StereoMatcherSettings matcher;  // the settings this frame was matched with
    // The full frame was matched at 1 / fullFrameScale of the resolution (1: full quality).
    int fullFrameScale = 1;
    cv::Rect focusRegion;  // matched at full quality inside its band (empty: none)
};

class StereoMatcherControls {
  public:
    explicit StereoMatcherControls(const StereoMatcherSettings& initial) : requested_(initial) {}

    // Any thread. nullopt: the whole frame at full quality.
    void setFocus(std::optional<StereoFocus> focus);
    // Any thread. Checked here (the message names the field at fault); a valid request is
    // applied from the next pair on, an invalid one changes nothing.
    Status requestSettings(const StereoMatcherSettings& settings);
    // The newest settings asked for (the ones the matcher runs on from the next pair).
    StereoMatcherSettings settings() const;
    // Any thread: the newest frame's view (nullptr before the first).
    std::shared_ptr<const StereoView> newestView() const;

    // The matching thread: applies the settings asked for, matches the pair at the focus (or
    // whole), puts the cloud into `frame` (a copy: the pipeline keeps its buffers) and
    // publishes the view of frame.sequence. `result` is the caller's, reused.
    Status runStereoStep(StereoPipeline& pipeline, const cv::Mat& left, const cv::Mat& right,
                         StereoResult& result, Frame& frame);

  private:
    mutable std::mutex mutex_;
    std::optional<StereoFocus> focus_;
    StereoMatcherSettings requested_;
    bool settingsPending_ = false;
    std::shared_ptr<const StereoView> view_;
    std::uint64_t stepsRun_ = 0;  // the matching thread's
};

}  // namespace vgr::stereo
