# vgr::drivers: Camera and Robot interfaces and their implementations. Uses core; no widgets.
add_library(vgr_drivers STATIC)
add_library(vgr::drivers ALIAS vgr_drivers)
vgr_set_warnings(vgr_drivers)
target_link_libraries(vgr_drivers
  PUBLIC vgr::core
  PRIVATE nlohmann_json::nlohmann_json opencv_imgcodecs)

target_sources(vgr_drivers PRIVATE
  Camera.h StereoMatching.h
  Robot.h
  RobotLimits.h RobotLimits.cpp
  CameraMountedRobot.h CameraMountedRobot.cpp
  DriverFactory.h DriverFactory.cpp)

add_subdirectory(sim)
add_subdirectory(playback)
add_subdirectory(egm)
add_subdirectory(stereo)
