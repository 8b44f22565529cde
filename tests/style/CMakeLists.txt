# House rules that a script can check. Label unit.
add_test(NAME style_clang_format
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(style_clang_format PROPERTIES LABELS unit TIMEOUT 120)
