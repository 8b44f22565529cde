# The vgr-operator executable: command line, composition of drivers and runtime, headless runner.
add_executable(vgr-operator
  main.cpp)
vgr_set_warnings(vgr-operator)
target_link_libraries(vgr-operator PRIVATE vgr::ui vgr::drivers vgr::core Qt6::Widgets)
install(TARGETS vgr-operator RUNTIME DESTINATION bin)
