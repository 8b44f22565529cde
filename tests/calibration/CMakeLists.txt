# Tests of core/calibration: boards, stereo calibration on real image pairs, its YAML file,
# hand-eye calibration and its poses.
function(vgr_calibration_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  vgr_set_warnings(${name})
  target_link_libraries(${name} PRIVATE vgr::core Qt6::Test opencv_calib3d opencv_imgcodecs
                                        opencv_aruco)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS unit)
endfunction()

vgr_calibration_test(test_calibration_stereo)
# The 13 real chessboard pairs of Debian's opencv-doc (packaging/install-deps.sh installs it).
set_tests_properties(test_calibration_stereo PROPERTIES
  ENVIRONMENT "VGR_OPENCV_DOC_DATA=/usr/share/doc/opencv-doc/examples/data")
vgr_calibration_test(test_calibration_hand_eye)
vgr_calibration_test(test_calibration_sim_cell)
target_link_libraries(test_calibration_sim_cell PRIVATE vgr::drivers)
set_tests_properties(test_calibration_sim_cell PROPERTIES LABELS integration)
vgr_calibration_test(test_calibration_coverage)

vgr_scale_test_timeouts()
