# GUI tests of the whole application: the real window on the real-time simulated cell (the app's
# own CellSession), on Xvfb. Labels gui and threads (the cell's runtime threads: the tsan preset
# runs them).
add_library(vgr_app_test_support STATIC CellWindowFixture.h CellWindowFixture.cpp)
vgr_set_warnings(vgr_app_test_support)
target_include_directories(vgr_app_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests/ui)
target_link_libraries(vgr_app_test_support PUBLIC vgr::app Qt6::Test)

find_program(VGR_XVFB_RUN xvfb-run REQUIRED)

# vgr_add_app_test(name source...): a QtTest executable on the whole app, on its own Xvfb.
function(vgr_add_app_test name)
  add_executable(${name} ${ARGN})
  vgr_set_warnings(${name})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE vgr_app_test_support)
  add_test(NAME ${name}
    COMMAND ${VGR_XVFB_RUN} -a -s "-screen 0 1600x1000x24" ${VGR_GUI_TEST_LAUNCHER}
            $<TARGET_FILE:${name}>)
  set_tests_properties(${name} PROPERTIES LABELS "gui;threads" TIMEOUT 90
    ENVIRONMENT "VGR_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR}/screenshots")
endfunction()

vgr_add_app_test(test_app_cloud test_app_cloud.cpp)
vgr_add_app_test(test_app_tracking test_app_tracking.cpp)
# The full-hide policy in the window: the mode bar and the image say the robot follows a prediction.
vgr_add_app_test(test_app_prediction_follow test_app_prediction_follow.cpp)
target_compile_definitions(test_app_prediction_follow PRIVATE
  VGR_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
# Record from the window: incremental, stops on STOP, on close and on a full disk.
vgr_add_app_test(test_app_window_recording test_app_window_recording.cpp)
# The transport bar of a playback cell: pause, step, slider, speed, a damaged frame, perception.
vgr_add_app_test(test_app_playback_transport test_app_playback_transport.cpp)
target_compile_definitions(test_app_playback_transport PRIVATE
  VGR_OPERATOR_EXE="$<TARGET_FILE:vgr-operator>")
add_dependencies(test_app_playback_transport vgr-operator)
# A failed pick is not reported as tracking; status bar and mode bar agree; no text is cut.
vgr_add_app_test(test_app_operator_messages test_app_operator_messages.cpp)

# The installed executable links and loads no Qt5 library (ldd, then a 1 s run with LD_DEBUG).
add_test(NAME test_app_loads_no_qt5
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_app_loads_no_qt5.sh ${PROJECT_BINARY_DIR} ${VGR_XVFB_RUN})
# The 1 s run is the whole window on the real-time cell (its threads): label threads.
set_tests_properties(test_app_loads_no_qt5 PROPERTIES LABELS "unit;threads" TIMEOUT 60
  ENVIRONMENT "VGR_GUI_TEST_PRELOAD=${VGR_GUI_TEST_PRELOAD}")
vgr_add_app_test(test_app_step test_app_step.cpp)
vgr_add_app_test(test_app_contour test_app_contour.cpp)

# --calibrate-stereo on opencv-doc's real chessboard pairs (packaging/install-deps.sh installs it).
add_test(NAME test_app_calibrate_stereo
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_app_calibrate_stereo.sh ${PROJECT_BINARY_DIR}
          /usr/share/doc/opencv-doc/examples/data)
set_tests_properties(test_app_calibrate_stereo PROPERTIES LABELS unit TIMEOUT 60)

# Cell files: loading, every kind of problem, --cell exit codes, save round trip and atomic save.
# Runs vgr-operator --headless (no display): label integration.
add_executable(test_app_cell_file test_app_cell_file.cpp)
vgr_set_warnings(test_app_cell_file)
set_target_properties(test_app_cell_file PROPERTIES AUTOMOC ON)
target_include_directories(test_app_cell_file PRIVATE ${PROJECT_SOURCE_DIR}/tests/closedloop)
target_link_libraries(test_app_cell_file PRIVATE vgr::app Qt6::Test)
target_compile_definitions(test_app_cell_file PRIVATE
  VGR_OPERATOR_EXE="$<TARGET_FILE:vgr-operator>"
  VGR_GAINS_DIR="${PROJECT_SOURCE_DIR}/resources/gains")
add_dependencies(test_app_cell_file vgr-operator)
add_test(NAME test_app_cell_file COMMAND test_app_cell_file)
# Its contour-car runs start the renderer's helper thread: label threads.
set_tests_properties(test_app_cell_file PROPERTIES LABELS "integration;threads" TIMEOUT 300)

# Cell → Open, a gain changed in the tuning panel, Cell → Save, and the cell opened again.
vgr_add_app_test(test_app_cell_menu test_app_cell_menu.cpp)

# --calibrate-hand-eye on the simulated calibration-board cell: table, mount, file, exit codes.
add_test(NAME test_app_calibrate_hand_eye
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_app_calibrate_hand_eye.sh ${PROJECT_BINARY_DIR})
set_tests_properties(test_app_calibrate_hand_eye PROPERTIES LABELS integration TIMEOUT 120)

# --headless --driver playback:DIR --mode watch over a recording made with --record; damaged
# frames; the drivers headless refuses. Runs vgr-operator (no display): label integration.
add_executable(test_app_headless_playback test_app_headless_playback.cpp)
vgr_set_warnings(test_app_headless_playback)
set_target_properties(test_app_headless_playback PROPERTIES AUTOMOC ON)
target_include_directories(test_app_headless_playback PRIVATE ${PROJECT_SOURCE_DIR}/tests/closedloop)
target_link_libraries(test_app_headless_playback PRIVATE Qt6::Core Qt6::Test)
target_compile_definitions(test_app_headless_playback PRIVATE
  VGR_OPERATOR_EXE="$<TARGET_FILE:vgr-operator>")
add_dependencies(test_app_headless_playback vgr-operator)
add_test(NAME test_app_headless_playback COMMAND test_app_headless_playback)
# The playback camera reads the recording on its own thread: label threads too.
set_tests_properties(test_app_headless_playback PROPERTIES LABELS "integration;threads"
  TIMEOUT 180)

# Every saved file is atomic: a failed write (a file-size limit standing in for a full disk)
# leaves the old file and reports the error.
add_executable(test_app_atomic_files test_app_atomic_files.cpp)
vgr_set_warnings(test_app_atomic_files)
set_target_properties(test_app_atomic_files PROPERTIES AUTOMOC ON)
target_link_libraries(test_app_atomic_files PRIVATE vgr::app Qt6::Test)
add_test(NAME test_app_atomic_files COMMAND test_app_atomic_files)
set_tests_properties(test_app_atomic_files PROPERTIES LABELS unit TIMEOUT 60)

# The window in English, German and Simplified Chinese at its default size: the translation in
# use, no text cut or said twice, a screenshot per language; View → Language is remembered.
vgr_add_app_test(test_app_languages test_app_languages.cpp)
set_tests_properties(test_app_languages PROPERTIES TIMEOUT 150)

# The Stereo tab on the matched paper scene (disparity, figures, a parameter reaching the
# matcher, Save into the cell file) and on a ray-cast scene (no matcher).
vgr_add_app_test(test_app_stereo_tab test_app_stereo_tab.cpp)
target_compile_definitions(test_app_stereo_tab PRIVATE
  VGR_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
set_tests_properties(test_app_stereo_tab PROPERTIES TIMEOUT 180)

# Long by nature, and longer on a loaded machine: the contour needs about 12 simulated seconds
# (35 s of wall time at load 10, more than 90 s under ctest -j8 beside other builds; on the
# simulated clock load slows it down instead of changing its figures), the languages test opens
# the window and its dialogs in three languages (46 s at load 10). The timeout is for a hang.
set_tests_properties(test_app_contour test_app_prediction_follow test_app_languages PROPERTIES
  TIMEOUT 300)

vgr_scale_test_timeouts()
