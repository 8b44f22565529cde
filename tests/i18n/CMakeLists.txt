# The translations against the sources: a .ts file that lupdate would change (a tr() text added,
# changed or removed without `--target update_translations`), or that holds an unfinished, empty
# or obsolete message, fails. Same source files, include path (the project root, so that contexts
# are vgr::ui::Class) and lupdate options as app/CMakeLists.txt's update_translations. Label unit.
get_property(ts_files GLOBAL PROPERTY VGR_TS_FILES)
get_property(ts_sources GLOBAL PROPERTY VGR_TS_SOURCES)
get_property(lupdate_options GLOBAL PROPERTY VGR_LUPDATE_OPTIONS)
string(REPLACE ";" "|" ts_files "${ts_files}")
string(REPLACE ";" "|" ts_sources "${ts_sources}")
string(REPLACE ";" "|" lupdate_options "${lupdate_options}")
add_test(NAME test_i18n_ts_up_to_date
  COMMAND ${CMAKE_COMMAND}
    -DLUPDATE=$<TARGET_FILE:Qt6::lupdate> -DLRELEASE=$<TARGET_FILE:Qt6::lrelease>
    -DTS_FILES=${ts_files} -DSOURCES=${ts_sources} -DOPTIONS=${lupdate_options}
    -DINCLUDE=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/ts-check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_ts_up_to_date.cmake)
set_tests_properties(test_i18n_ts_up_to_date PROPERTIES LABELS unit TIMEOUT 120)

# The language chosen by the system's locale, --language and the remembered choice (--help).
add_test(NAME test_i18n_language_choice
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_i18n_language_choice.sh $<TARGET_FILE:vgr-operator>)
set_tests_properties(test_i18n_language_choice PROPERTIES LABELS unit TIMEOUT 60)

vgr_scale_test_timeouts()
