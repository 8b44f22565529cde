# Sources of core/stereo, added to vgr::core: the stereo matcher's settings and their JSON form,
# the rectification, OpenCV's matchers and the pipeline from a raw pair to the organized cloud.
target_sources(vgr_core PRIVATE
  StereoMatcherSettings.h StereoMatcherSettings.cpp
  StereoMatcherSettingsJson.h StereoMatcherSettingsJson.cpp
  StereoRectification.h StereoRectification.cpp
  DisparityMatcher.h DisparityMatcher.cpp
  StereoPipeline.h StereoPipeline.cpp)
target_sources(vgr_core PRIVATE
  DisparityEvaluation.h DisparityEvaluation.cpp)
target_sources(vgr_core PRIVATE
  StereoFocusPrediction.h StereoFocusPrediction.cpp)
target_sources(vgr_core PRIVATE
  StereoMatcherControls.h StereoMatcherControls.cpp)
