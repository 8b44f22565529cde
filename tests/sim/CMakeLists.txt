# sim tests: scene files, the stereo renderer, the robot model, the cell's clocks.
foreach(name sim_scene_loader sim_stereo_renderer sim_robot_dynamics sim_cell)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE vgr::drivers Qt6::Test)
  set_target_properties(test_${name} PROPERTIES AUTOMOC ON)
  vgr_set_warnings(test_${name})
  add_test(NAME test_${name} COMMAND test_${name})
  set_tests_properties(test_${name} PROPERTIES LABELS unit TIMEOUT 120)
endforeach()
# The cell's real-time threads are exercised here: run under the tsan preset too.
set_tests_properties(test_sim_cell PROPERTIES LABELS "unit;threads")
# The renderer casts a car's rows on its helper thread (WorkerThread): under tsan too.
set_tests_properties(test_sim_stereo_renderer PROPERTIES LABELS "unit;threads")
# A scene whose cloud the stereo pipeline matches (resources/scenes/matched).
add_executable(test_sim_matched_depth test_sim_matched_depth.cpp)
target_link_libraries(test_sim_matched_depth PRIVATE vgr::drivers Qt6::Test)
target_compile_definitions(test_sim_matched_depth PRIVATE
  VGR_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
set_target_properties(test_sim_matched_depth PROPERTIES AUTOMOC ON)
vgr_set_warnings(test_sim_matched_depth)
add_test(NAME test_sim_matched_depth COMMAND test_sim_matched_depth)
set_tests_properties(test_sim_matched_depth PROPERTIES LABELS unit TIMEOUT 120)

vgr_scale_test_timeouts()
