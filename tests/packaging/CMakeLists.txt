# The Debian package, built with cpack from this build tree and unpacked into a scratch root.
add_test(NAME test_packaging_deb
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_packaging_deb.sh ${PROJECT_BINARY_DIR}
          ${PROJECT_VERSION} ${VGR_APP_ID})
set_tests_properties(test_packaging_deb PROPERTIES LABELS integration TIMEOUT 240)

vgr_scale_test_timeouts()
