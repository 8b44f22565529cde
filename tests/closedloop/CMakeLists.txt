# Closed-loop scenario tests: the headless runner on the simulated cell, judged on its report.
add_executable(test_closedloop_headless_runs test_closedloop_headless_runs.cpp)
vgr_set_warnings(test_closedloop_headless_runs)
target_link_libraries(test_closedloop_headless_runs PRIVATE Qt6::Test)
target_compile_definitions(test_closedloop_headless_runs PRIVATE
  VGR_OPERATOR_EXE="$<TARGET_FILE:vgr-operator>")
add_dependencies(test_closedloop_headless_runs vgr-operator)
add_test(NAME test_closedloop_headless_runs COMMAND test_closedloop_headless_runs)
# Each case runs the simulator for up to 60 s, in lockstep: as fast as the machine allows, which
# on two busy cores (a parallel ctest) is several times slower than real time, past QtTest's
# 300 s limit per test function. The test's own limit is ctest's.
set_tests_properties(test_closedloop_headless_runs PROPERTIES LABELS integration TIMEOUT 900
  ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=900000")
