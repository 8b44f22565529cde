# Tests of core/stereo (matcher settings, rectification, the pipeline on synthetic rectified
# pairs with a known disparity) and of the stereo camera driver.
add_library(vgr_stereo_test_pairs STATIC SyntheticPair.h SyntheticPair.cpp)
vgr_set_warnings(vgr_stereo_test_pairs)
target_link_libraries(vgr_stereo_test_pairs PUBLIC vgr::core)

function(vgr_stereo_test name label)
  add_executable(${name} ${name}.cpp)
  vgr_set_warnings(${name})
  target_link_libraries(${name} PRIVATE vgr::core vgr_stereo_test_pairs Qt6::Test ${ARGN})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label})
endfunction()

vgr_stereo_test(test_stereo_matching unit)
vgr_stereo_test(test_stereo_settings unit)
vgr_stereo_test(test_stereo_rectification unit opencv_imgproc)
vgr_stereo_test(test_stereo_camera_driver integration vgr::drivers opencv_imgcodecs)
set_tests_properties(test_stereo_camera_driver PROPERTIES LABELS "integration;threads"
  ENVIRONMENT "OPENCV_LOG_LEVEL=ERROR")
# The stereo camera's focused matching on recorded 640x480 pairs: as good at the target as the
# full frame, and faster.
vgr_stereo_test(test_stereo_camera_focus integration vgr::drivers opencv_imgcodecs)
set_tests_properties(test_stereo_camera_focus PROPERTIES LABELS "integration;threads"
  ENVIRONMENT "OPENCV_LOG_LEVEL=ERROR" TIMEOUT 180)

vgr_scale_test_timeouts()
