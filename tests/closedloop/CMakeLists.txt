# Closed-loop scenario tests: the headless runner on the simulated cell, judged on its report.
add_executable(test_closedloop_headless_runs test_closedloop_headless_runs.cpp)
vgr_set_warnings(test_closedloop_headless_runs)
target_link_libraries(test_closedloop_headless_runs PRIVATE Qt6::Test)
target_compile_definitions(test_closedloop_headless_runs PRIVATE
  VGR_OPERATOR_EXE="$<TARGET_FILE:vgr-operator>")
add_dependencies(test_closedloop_headless_runs vgr-operator)
add_test(NAME test_closedloop_headless_runs COMMAND test_closedloop_headless_runs)
set_tests_properties(test_closedloop_headless_runs PROPERTIES LABELS integration TIMEOUT 900)
