# vgr::core: algorithms and data types. No Qt here, by design (docs/architecture.md, the
# dependency rule).
add_library(vgr_core STATIC)
add_library(vgr::core ALIAS vgr_core)
vgr_set_warnings(vgr_core)
target_include_directories(vgr_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vgr_core
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d Threads::Threads
         nlohmann_json::nlohmann_json)

target_sources(vgr_core PRIVATE
  common/Status.h
  common/JsonReader.h common/JsonReader.cpp
  common/AtomicFile.h common/AtomicFile.cpp
  common/RealtimePriority.h common/RealtimePriority.cpp
  camera/Frame.h
  geometry/Pose.h geometry/Pose.cpp
  geometry/SteadyTurn.h geometry/SteadyTurn.cpp
  robot/RobotTypes.h robot/RobotTypes.cpp
  runtime/Mailbox.h
  runtime/OperatorSession.h runtime/OperatorSession.cpp
  runtime/PoseHistory.h runtime/PoseHistory.cpp
  runtime/RunStatistics.h runtime/RunStatistics.cpp
  runtime/LatencyHistogram.h runtime/LatencyHistogram.cpp
  runtime/TrackingStage.h runtime/TrackingStage.cpp
  runtime/ContourGuide.h runtime/ContourGuide.cpp
  runtime/ControlStage.h runtime/ControlStage.cpp
  runtime/CellLoop.h runtime/CellLoop.cpp
  runtime/RealtimeRuntime.h runtime/RealtimeRuntime.cpp)

# Each area lists its own sources, so that work in one never edits another's list.
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(recording)
add_subdirectory(calibration)
add_subdirectory(stereo)
