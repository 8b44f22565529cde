# GUI tests: real widgets on a real X server (Xvfb, Mesa llvmpipe for VTK), label gui.
add_library(vgr_ui_test_support STATIC FakeOperatorSession.h FakeOperatorSession.cpp)
vgr_set_warnings(vgr_ui_test_support)
target_link_libraries(vgr_ui_test_support PUBLIC vgr::core)

find_program(VGR_XVFB_RUN xvfb-run REQUIRED)

# vgr_add_gui_test(name source...): a QtTest executable run under its own Xvfb display.
function(vgr_add_gui_test name)
  add_executable(${name} ${ARGN})
  vgr_set_warnings(${name})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE vgr::ui vgr_ui_test_support Qt6::Test)
  add_test(NAME ${name}
    COMMAND ${VGR_XVFB_RUN} -a -s "-screen 0 1600x1000x24" ${VGR_GUI_TEST_LAUNCHER}
            $<TARGET_FILE:${name}>)
  set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT 60
    ENVIRONMENT "VGR_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR}/screenshots")
endfunction()

vgr_add_gui_test(test_ui_image_view test_ui_image_view.cpp)
vgr_add_gui_test(test_ui_cloud_view test_ui_cloud_view.cpp)
vgr_add_gui_test(test_ui_tuning_panel test_ui_tuning_panel.cpp)
vgr_add_gui_test(test_ui_main_window test_ui_main_window.cpp)
vgr_add_gui_test(test_ui_driver_dialog test_ui_driver_dialog.cpp)

# The calibration dialogs on the simulated calibration-board cell, in lockstep.
add_library(vgr_ui_sim_support STATIC LockstepSimSession.h LockstepSimSession.cpp CalibrationCell.h)
vgr_set_warnings(vgr_ui_sim_support)
target_link_libraries(vgr_ui_sim_support PUBLIC vgr::core vgr::drivers Qt6::Core)
vgr_add_gui_test(test_ui_stereo_calibration test_ui_stereo_calibration.cpp)
target_link_libraries(test_ui_stereo_calibration PRIVATE vgr_ui_sim_support)
vgr_add_gui_test(test_ui_hand_eye_calibration test_ui_hand_eye_calibration.cpp)
target_link_libraries(test_ui_hand_eye_calibration PRIVATE vgr_ui_sim_support)
# The dialogs detect boards and calibrate in Qt Concurrent workers: label threads too.
set_tests_properties(test_ui_stereo_calibration test_ui_hand_eye_calibration PROPERTIES
  TIMEOUT 240 LABELS "gui;threads")
vgr_add_gui_test(test_ui_toolbar_icons test_ui_toolbar_icons.cpp)

vgr_scale_test_timeouts()
