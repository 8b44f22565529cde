# The vgr-operator executable: command line, composition of drivers and runtime, headless runner.
# Everything but main() is the vgr_app library, so that tests can drive the whole application.
# Built-in cells: resources/cells/*.json compiled in (as the scenes are), so the binary needs no
# data path.
include(VgrEmbedJson)
vgr_embed_json(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/BuiltinCellTexts.cpp
  HEADER app/BuiltinCells.h NAMESPACE vgr::app FUNCTION builtinCellTexts TYPE BuiltinCellText
  FILES
    ${PROJECT_SOURCE_DIR}/resources/cells/paper-tracking.json
    ${PROJECT_SOURCE_DIR}/resources/cells/contour-car.json)

add_library(vgr_app STATIC
  CommandLine.h CommandLine.cpp
  CommandLineOptions.h CommandLineOptions.cpp
  ScenarioSetup.h ScenarioSetup.cpp
  HeadlessRunner.h HeadlessRunner.cpp
  PlaybackWatch.h PlaybackWatch.cpp
  SoakRunner.h SoakRunner.cpp
  StereoCalibrationCommand.h StereoCalibrationCommand.cpp
  CellFile.h CellFile.cpp
  CellFileSave.h CellFileSave.cpp
  BuiltinCells.h ${CMAKE_CURRENT_BINARY_DIR}/BuiltinCellTexts.cpp
  CellWindowController.h CellWindowController.cpp
  HandEyeCalibrationCommand.h HandEyeCalibrationCommand.cpp
  CellConfiguration.h CellConfiguration.cpp
  ClosedLoopRunner.h ClosedLoopRunner.cpp
  ExitCode.h
  RecordingSession.h RecordingSession.cpp
  CellRecorder.h CellRecorder.cpp
  RunRecording.h RunRecording.cpp
  RunReport.h RunReport.cpp
  RunTelemetry.h RunTelemetry.cpp
  ScriptedOperator.h ScriptedOperator.cpp
  TruthMeasurement.h TruthMeasurement.cpp
  CellSession.h CellSession.cpp
  PacedLockstepRuntime.h PacedLockstepRuntime.cpp
  StereoMatcherFocus.h
  StereoTabBinding.h StereoTabBinding.cpp
  GuiMain.h GuiMain.cpp)
add_library(vgr::app ALIAS vgr_app)
vgr_set_warnings(vgr_app)
set_target_properties(vgr_app PROPERTIES AUTOMOC ON)
target_compile_definitions(vgr_app PUBLIC VGR_VERSION="${PROJECT_VERSION}")
target_link_libraries(vgr_app
  PUBLIC vgr::ui vgr::drivers vgr::core Qt6::Widgets
  PRIVATE nlohmann_json::nlohmann_json Qt6::Concurrent)

add_executable(vgr-operator main.cpp)
vgr_set_warnings(vgr-operator)
target_link_libraries(vgr-operator PRIVATE vgr::app)
install(TARGETS vgr-operator RUNTIME DESTINATION bin)

# Translations of the window's texts, compiled by lrelease, embedded in vgr_app as :/i18n/*.qm
# (so the app and its tests have them) and also installed (share/vgr-operator/translations),
# where a plant can drop an updated one. `cmake --build <dir> --target update_translations`
# refreshes the .ts files from the sources (messages gone from the sources are dropped, not kept
# as obsolete); test_i18n_ts_up_to_date fails when a .ts file is behind the sources or has an
# unfinished message, with the same sources and options (global properties below).
set(VGR_TS_FILES
  ${PROJECT_SOURCE_DIR}/translations/vgr-operator_de.ts
  ${PROJECT_SOURCE_DIR}/translations/vgr-operator_zh_CN.ts)
# lupdate gets files (Qt 6.4's qt_add_translations does not take folders), found again when one
# is added; it resolves "ui/X.h" through the project root, so contexts are vgr::ui::X.
file(GLOB VGR_TS_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/ui/*.h ${PROJECT_SOURCE_DIR}/ui/*.cpp
  ${PROJECT_SOURCE_DIR}/app/*.h ${PROJECT_SOURCE_DIR}/app/*.cpp)
set(VGR_LUPDATE_OPTIONS -no-obsolete -locations absolute)
set_property(GLOBAL PROPERTY VGR_TS_FILES ${VGR_TS_FILES})
set_property(GLOBAL PROPERTY VGR_TS_SOURCES ${VGR_TS_SOURCES})
set_property(GLOBAL PROPERTY VGR_LUPDATE_OPTIONS ${VGR_LUPDATE_OPTIONS})
qt_add_translations(vgr_app
  TS_FILES ${VGR_TS_FILES}
  SOURCES ${VGR_TS_SOURCES}
  LUPDATE_OPTIONS ${VGR_LUPDATE_OPTIONS}
  RESOURCE_PREFIX /i18n)
foreach(ts IN LISTS VGR_TS_FILES)
  get_filename_component(qm ${ts} NAME_WE)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${qm}.qm DESTINATION share/vgr-operator/translations)
endforeach()
