# House rules that a script can check. Label unit.
add_test(NAME test_style_clang_format
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_style_clang_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(test_style_clang_format PROPERTIES LABELS unit TIMEOUT 120)

vgr_scale_test_timeouts()
