# Test executables, one folder per area. Labels: unit, integration, gui, threads (run by the
# tsan preset).
set(CMAKE_AUTOMOC ON)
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
