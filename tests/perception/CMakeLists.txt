# perception tests: synthetic organized clouds with known truth, and the simulated paper scene.
add_library(vgr_perception_test_scene STATIC SyntheticScene.h SyntheticScene.cpp)
vgr_set_warnings(vgr_perception_test_scene)
target_link_libraries(vgr_perception_test_scene PUBLIC vgr::core)

set(_vgr_perception_unit_tests PreprocessAndBlobsTest SurfaceAndFilterTest TargetTrackerTest PartialViewTest)
foreach(_test IN LISTS _vgr_perception_unit_tests)
  add_executable(perception_${_test} ${_test}.cpp)
  set_target_properties(perception_${_test} PROPERTIES AUTOMOC ON)
  vgr_set_warnings(perception_${_test})
  target_link_libraries(perception_${_test} PRIVATE vgr_perception_test_scene vgr::core Qt6::Test)
  add_test(NAME perception_${_test} COMMAND perception_${_test})
  set_tests_properties(perception_${_test} PROPERTIES LABELS unit)
endforeach()

# On the simulated paper scene (needs the simulated cell from vgr::drivers).
add_executable(perception_PaperSceneTest PaperSceneTest.cpp)
set_target_properties(perception_PaperSceneTest PROPERTIES AUTOMOC ON)
vgr_set_warnings(perception_PaperSceneTest)
target_link_libraries(perception_PaperSceneTest PRIVATE vgr::core vgr::drivers Qt6::Test opencv_imgcodecs)
add_test(NAME perception_PaperSceneTest COMMAND perception_PaperSceneTest)
set_tests_properties(perception_PaperSceneTest PROPERTIES LABELS integration)

# The run-based blob analysis against the straightforward whole-image path (OpenCV), on the
# simulated paper scene, rendered synthetic clouds and random masks.
add_executable(perception_BlobPathEqualityTest BlobPathEqualityTest.cpp)
set_target_properties(perception_BlobPathEqualityTest PROPERTIES AUTOMOC ON)
vgr_set_warnings(perception_BlobPathEqualityTest)
target_link_libraries(perception_BlobPathEqualityTest PRIVATE vgr_perception_test_scene vgr::core vgr::drivers
  Qt6::Test)
add_test(NAME perception_BlobPathEqualityTest COMMAND perception_BlobPathEqualityTest)
set_tests_properties(perception_BlobPathEqualityTest PROPERTIES LABELS unit)
