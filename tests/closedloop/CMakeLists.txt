# Closed-loop scenario tests: the headless runner on the simulated cell, judged on its report.
# Each case runs the simulator for up to 60 s, in lockstep: as fast as the machine allows, which
# on two busy cores (a parallel ctest) is several times slower than real time, past QtTest's
# 300 s limit per test function. The test's own limit is ctest's. Label threads: the renderer
# casts a car's rows on a helper thread (StereoRenderer's WorkerThread), the matched-depth scenes
# match on it, so the tsan preset runs these too.
function(vgr_add_closedloop_test name)
  add_executable(${name} ${name}.cpp HeadlessRun.h)
  vgr_set_warnings(${name})
  target_link_libraries(${name} PRIVATE Qt6::Test)
  target_compile_definitions(${name} PRIVATE VGR_OPERATOR_EXE="$<TARGET_FILE:vgr-operator>"
    VGR_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
  add_dependencies(${name} vgr-operator)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "integration;threads" TIMEOUT 900
    ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=900000")
endfunction()

vgr_add_closedloop_test(test_closedloop_headless_runs)
vgr_add_closedloop_test(test_closedloop_run_report)
vgr_add_closedloop_test(test_closedloop_matched_depth)

add_executable(test_closedloop_camera_mount test_closedloop_camera_mount.cpp)
vgr_set_warnings(test_closedloop_camera_mount)
target_link_libraries(test_closedloop_camera_mount PRIVATE vgr::core Qt6::Test opencv_core)
target_compile_definitions(test_closedloop_camera_mount PRIVATE
  VGR_OPERATOR_EXE="$<TARGET_FILE:vgr-operator>"
  VGR_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
add_dependencies(test_closedloop_camera_mount vgr-operator)
add_test(NAME test_closedloop_camera_mount COMMAND test_closedloop_camera_mount)
set_tests_properties(test_closedloop_camera_mount PROPERTIES LABELS "integration;threads"
  TIMEOUT 600)

# The operator monkey: a seeded random operator on the real session, in lockstep on the
# simulated cell, every invariant checked after every action (OperatorMonkey.h).
add_executable(test_closedloop_operator_monkey test_closedloop_operator_monkey.cpp
  OperatorMonkey.h OperatorMonkey.cpp SessionInvariants.h SessionInvariants.cpp)
vgr_set_warnings(test_closedloop_operator_monkey)
target_link_libraries(test_closedloop_operator_monkey PRIVATE vgr::app)
add_test(NAME test_closedloop_operator_monkey COMMAND test_closedloop_operator_monkey 3 40)
# Its contour-car seeds start the renderer's helper thread: label threads.
set_tests_properties(test_closedloop_operator_monkey PROPERTIES LABELS "integration;threads"
  TIMEOUT 300)

vgr_scale_test_timeouts()
