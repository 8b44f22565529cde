# Test executables, one folder per area. Labels: unit, integration, gui, threads (run by the
# tsan preset).
set(CMAKE_AUTOMOC ON)

# A sanitized build runs several times slower (the GUI tests 3 to 10 times): the asan and tsan
# presets set VGR_TEST_TIMEOUT_SCALE, and each test folder ends with vgr_scale_test_timeouts(),
# which multiplies the TIMEOUT of every test of that folder (a limit is for a hang, never a
# figure a test judges). A test without its own TIMEOUT takes the preset's.
set(VGR_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor on every test's TIMEOUT (sanitizer presets)")
# The asan preset keeps Mesa's DRI driver loaded in the GUI tests (VGR_GUI_TEST_PRELOAD, put in
# LD_PRELOAD of the test inside xvfb-run, not of Xvfb): each VTK render window opens its own X
# display, and closing it unloads the driver, which leaves 2 blocks of 56 bytes per load behind
# in memory it never frees; once unloaded, LeakSanitizer cannot name the module, so no
# suppression can match them. Loaded once for the whole process, the driver is never unloaded.
set(VGR_GUI_TEST_PRELOAD "" CACHE STRING "Libraries preloaded into each GUI test (asan preset)")
set(VGR_GUI_TEST_LAUNCHER "")
if(VGR_GUI_TEST_PRELOAD)
  set(VGR_GUI_TEST_LAUNCHER env LD_PRELOAD=${VGR_GUI_TEST_PRELOAD})
endif()

function(vgr_scale_test_timeouts)
  if(VGR_TEST_TIMEOUT_SCALE EQUAL 1)
    return()
  endif()
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS tests)
    get_test_property(${test} TIMEOUT timeout)
    if(timeout)
      math(EXPR timeout "${timeout} * ${VGR_TEST_TIMEOUT_SCALE}")
      set_tests_properties(${test} PROPERTIES TIMEOUT ${timeout})
    endif()
  endforeach()
endfunction()
include(VgrPcl)  # for the PCD interoperability test and vgr-bench; optional
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(egm)
add_subdirectory(control)
add_subdirectory(perception)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(closedloop)
add_subdirectory(calibration)
add_subdirectory(stereo)
add_subdirectory(style)
add_subdirectory(packaging)
add_subdirectory(i18n)
add_subdirectory(fuzz)
add_subdirectory(campaign)
