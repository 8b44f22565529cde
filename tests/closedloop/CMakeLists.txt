# Closed-loop scenario tests: the headless runner on the simulated cell, judged on its report.
add_executable(test_closedloop_headless_runs test_closedloop_headless_runs.cpp)
vgr_set_warnings(test_closedloop_headless_runs)
target_link_libraries(test_closedloop_headless_runs PRIVATE Qt6::Test)
target_compile_definitions(test_closedloop_headless_runs PRIVATE
  VGR_OPERATOR_EXE="$<TARGET_FILE:vgr-operator>")
add_dependencies(test_closedloop_headless_runs vgr-operator)
add_test(NAME test_closedloop_headless_runs COMMAND test_closedloop_headless_runs)
set_tests_properties(test_closedloop_headless_runs PROPERTIES LABELS integration TIMEOUT 900)

add_executable(test_closedloop_camera_mount test_closedloop_camera_mount.cpp)
vgr_set_warnings(test_closedloop_camera_mount)
target_link_libraries(test_closedloop_camera_mount PRIVATE vgr::core Qt6::Test opencv_core)
target_compile_definitions(test_closedloop_camera_mount PRIVATE
  VGR_OPERATOR_EXE="$<TARGET_FILE:vgr-operator>"
  VGR_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
add_dependencies(test_closedloop_camera_mount vgr-operator)
add_test(NAME test_closedloop_camera_mount COMMAND test_closedloop_camera_mount)
set_tests_properties(test_closedloop_camera_mount PROPERTIES LABELS integration TIMEOUT 600)
