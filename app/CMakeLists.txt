# The vgr-operator executable: command line, composition of drivers and runtime, headless runner.
add_executable(vgr-operator
  main.cpp
  CommandLine.h CommandLine.cpp
  ScenarioSetup.h ScenarioSetup.cpp
  HeadlessRunner.h HeadlessRunner.cpp
  CellConfiguration.h CellConfiguration.cpp
  ClosedLoopRunner.h ClosedLoopRunner.cpp
  RunReport.h RunReport.cpp
  CellSession.h CellSession.cpp
  GuiMain.h GuiMain.cpp)
vgr_set_warnings(vgr-operator)
target_compile_definitions(vgr-operator PRIVATE VGR_VERSION="${PROJECT_VERSION}")
target_link_libraries(vgr-operator PRIVATE
  vgr::ui vgr::drivers vgr::core Qt6::Widgets nlohmann_json::nlohmann_json)
install(TARGETS vgr-operator RUNTIME DESTINATION bin)
