# vgr-egm-sim: a virtual ABB controller speaking EGM over UDP, for running the app without a
# robot and for testing the EGM driver.
add_executable(vgr-egm-sim main.cpp)
target_link_libraries(vgr-egm-sim PRIVATE vgr::drivers)
vgr_set_warnings(vgr-egm-sim)
install(TARGETS vgr-egm-sim RUNTIME DESTINATION bin)
