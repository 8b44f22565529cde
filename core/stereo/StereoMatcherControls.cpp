#include "core/stereo/StereoMatcherControls.h"

#include <chrono>

namespace vgr::stereo {

void StereoMatcherControls::setFocus(std::optional<StereoFocus> focus) {
    std::lock_guard lock(mutex_);
    focus_ = focus;
}

Status StereoMatcherControls::requestSettings(const StereoMatcherSettings& settings) {
    if (Status s = validate(settings); !s) return Status::failure("stereo matcher: " + s.message());
    std::lock_guard lock(mutex_);
    requested_ = settings;
    settingsPending_ = true;
    return Status::success();
}

StereoMatcherSettings StereoMatcherControls::settings() const {
    std::lock_guard lock(mutex_);
    return requested_;
}

std::shared_ptr<const StereoView> StereoMatcherControls::newestView() const {
    std::lock_guard lock(mutex_);
    return view_;
}

Status StereoMatcherControls::runStereoStep(StereoPipeline& pipeline, const cv::Mat& left,
                                            const cv::Mat& right, StereoResult& result,
                                            Frame& frame) {
    std::optional<StereoFocus> focus;
    std::optional<StereoMatcherSettings> pending;
    {
        std::lock_guard lock(mutex_);
        focus = focus_;
        if (settingsPending_) pending = requested_;
        settingsPending_ = false;
    }
    // Checked when asked for, so this cannot fail.
    if (pending) (void)pipeline.setMatcherSettings(*pending);
    const Status matched = focus ? pipeline.processFocused(left, right, *focus, {}, result)
                                 : pipeline.process(left, right, result);
    if (!matched) return matched;
    frame.cloud = result.cloud.clone();
    auto view = std::make_shared<StereoView>();
    view->frameSequence = frame.sequence;
    view->timestampS = frame.timestampS;
    view->disparity = result.disparity.clone();
    view->timing = result.timing;
    view->matcher = pipeline.settings();
    view->fullFrameScale = result.fullFrameScale;
    view->focusRegion = result.matchedRegion;
    view->stepsRun = ++stepsRun_;
    view->steadyS =
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    std::lock_guard lock(mutex_);
    view_ = std::move(view);
    return Status::success();
}

}  // namespace vgr::stereo
