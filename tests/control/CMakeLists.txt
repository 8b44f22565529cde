# control tests: PID numerics, step metrics, gain profiles, safety, watchdog, relay tuning, servo,
# and closed loops on a plant with the cell's timing (TestPlant).
add_library(vgr_control_testplant STATIC TestPlant.h TestPlant.cpp ClosedLoop.h ClosedLoop.cpp)
vgr_set_warnings(vgr_control_testplant)
target_link_libraries(vgr_control_testplant PUBLIC vgr::core)
target_include_directories(vgr_control_testplant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

function(vgr_control_test name)
  add_executable(${name} ${name}.cpp)
  vgr_set_warnings(${name})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE vgr_control_testplant vgr::core Qt6::Test)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 60)
endfunction()

vgr_control_test(test_control_axis_controller)
vgr_control_test(test_control_step_metrics)
vgr_control_test(test_control_gain_profiles)
vgr_control_test(test_control_safety_limiter)
vgr_control_test(test_control_watchdog)
vgr_control_test(test_control_relay_autotune)
vgr_control_test(test_control_pose_servo)
vgr_control_test(test_control_closed_loop_step)

# Not a test: runs the relay auto-tune on the full simulated cell and prints the proposed profile
# (how resources/gains/default.json was made), then the step metrics of every profile on the
# TestPlant, the other plant that test_control_closed_loop_step checks the shipped profile on.
add_executable(control_tune control_tune.cpp)
vgr_set_warnings(control_tune)
target_link_libraries(control_tune PRIVATE vgr_control_testplant vgr::core vgr::drivers)

vgr_scale_test_timeouts()
