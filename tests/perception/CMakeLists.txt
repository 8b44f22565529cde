# perception tests: synthetic organized clouds with known truth, and the simulated paper scene.
add_library(vgr_perception_test_scene STATIC SyntheticScene.h SyntheticScene.cpp)
vgr_set_warnings(vgr_perception_test_scene)
target_link_libraries(vgr_perception_test_scene PUBLIC vgr::core)

# vgr_perception_test(name label libraries...): test_perception_NAME from test_perception_NAME.cpp.
function(vgr_perception_test name label)
  set(_target test_perception_${name})
  add_executable(${_target} ${_target}.cpp)
  set_target_properties(${_target} PROPERTIES AUTOMOC ON)
  vgr_set_warnings(${_target})
  target_link_libraries(${_target} PRIVATE vgr::core Qt6::Test ${ARGN})
  add_test(NAME ${_target} COMMAND ${_target})
  set_tests_properties(${_target} PROPERTIES LABELS ${label})
endfunction()

vgr_perception_test(preprocess_and_blobs unit vgr_perception_test_scene)
vgr_perception_test(surface_and_filter unit vgr_perception_test_scene)
vgr_perception_test(target_tracker unit vgr_perception_test_scene)
vgr_perception_test(partial_view unit vgr_perception_test_scene)
vgr_perception_test(outline_symmetry unit vgr_perception_test_scene)
vgr_perception_test(yaw_rate_fit unit)

# On the simulated paper scene (needs the simulated cell from vgr::drivers).
vgr_perception_test(paper_scene integration vgr::drivers opencv_imgcodecs)

# The run-based blob analysis against the straightforward whole-image path (OpenCV), on the
# simulated paper scene, rendered synthetic clouds and random masks.
vgr_perception_test(blob_path_equality unit vgr_perception_test_scene vgr::drivers)

vgr_scale_test_timeouts()
