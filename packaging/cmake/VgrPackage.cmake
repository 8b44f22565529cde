# Installation layout and the Debian package (cpack -G DEB from the release build).
# The desktop entry, AppStream metainfo and icon share the application id; the man page is the
# executable's own --help-man, written at build time, so it lists exactly what --help does.
include(GNUInstallDirs)

# A plant that ships its own build can set these at configure time (cmake -DVGR_HOMEPAGE_URL=…).
set(VGR_APP_ID "org.vgr.operator" CACHE STRING
    "Application id, reverse DNS (desktop entry, AppStream id, icon name)")
set(VGR_HOMEPAGE_URL "${PROJECT_HOMEPAGE_URL}" CACHE STRING
    "Project home page: AppStream <url type=homepage> and the package's Homepage field")
set(VGR_SCREENSHOT_URL "${VGR_HOMEPAGE_URL}/docs/screenshot.png" CACHE STRING
    "The AppStream screenshot (docs/screenshot.png as the home page serves it)")
if(NOT VGR_HOMEPAGE_URL MATCHES "^https?://[^/]+\\.[^/]+" OR VGR_HOMEPAGE_URL MATCHES "example\\.(com|org|net)")
  message(FATAL_ERROR "VGR_HOMEPAGE_URL '${VGR_HOMEPAGE_URL}' is not a real http(s) address")
endif()

set(vgr_linux ${PROJECT_SOURCE_DIR}/packaging/linux)
configure_file(${vgr_linux}/vgr-operator.desktop.in ${PROJECT_BINARY_DIR}/${VGR_APP_ID}.desktop @ONLY)
configure_file(${vgr_linux}/vgr-operator.metainfo.xml.in
               ${PROJECT_BINARY_DIR}/${VGR_APP_ID}.metainfo.xml @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/${VGR_APP_ID}.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_BINARY_DIR}/${VGR_APP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${vgr_linux}/vgr-operator.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME ${VGR_APP_ID}.svg)

# The man page: vgr-operator --help-man needs no display.
set(vgr_man ${PROJECT_BINARY_DIR}/man/vgr-operator.1)
add_custom_command(
  OUTPUT ${vgr_man}.gz
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
  COMMAND sh -c "\"$1\" --help-man > \"$2\" && gzip -9nf \"$2\"" sh
          $<TARGET_FILE:vgr-operator> ${vgr_man}
  DEPENDS vgr-operator
  COMMENT "Writing the man page vgr-operator.1 from vgr-operator --help-man"
  VERBATIM)
add_custom_target(vgr-operator-man ALL DEPENDS ${vgr_man}.gz)
install(FILES ${vgr_man}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vgr-operator)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "vgr-operator")
set(CPACK_PACKAGE_CONTACT "vgr-operator maintainers <maintainers@vgr-operator.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "operator application for vision-guided robots")
set(CPACK_PACKAGE_DESCRIPTION
    "A stereo camera on the flange of a 6-axis arm gives an organized point cloud; the operator\n"
    "clicks a target and the robot follows it, or picks a contour and the robot follows the\n"
    "surface. Six PID loops with step tests and auto-tune, a safety limiter on every command,\n"
    "stereo and hand-eye calibration, ABB EGM, and a simulated cell that needs no hardware.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${VGR_HOMEPAGE_URL})
# Runtime dependencies from the executables' libraries (dpkg-shlibdeps), never -dev packages.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded with dlopen, which dpkg-shlibdeps cannot see: Qt's X11 platform plugin, its SVG icon
# engine (the tool bar icons) and Mesa's GL drivers, which the cloud view renders with.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libqt6svg6, libgl1-mesa-dri")
# The window in Simplified Chinese needs a CJK font (else empty boxes); Qt's own translations
# give the standard dialog buttons in German and Chinese. Both are wanted, not required.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-noto-cjk | fonts-wqy-microhei, qt6-translations-l10n")
set(CPACK_STRIP_FILES ON)
include(CPack)
