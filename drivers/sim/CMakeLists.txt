# Sources of drivers/sim, added to vgr::drivers: the simulated cell (scene files, a ray-cast
# stereo camera, robot dynamics, lockstep and real-time clocks).
include(VgrEmbedJson)
vgr_embed_json(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/BuiltinSceneTexts.cpp
  HEADER drivers/sim/BuiltinScenes.h NAMESPACE vgr::sim FUNCTION builtinSceneTexts
  TYPE BuiltinSceneText
  FILES
    ${PROJECT_SOURCE_DIR}/resources/scenes/paper-tracking.json
    ${PROJECT_SOURCE_DIR}/resources/scenes/contour-car.json
    ${PROJECT_SOURCE_DIR}/resources/scenes/calibration-board.json)

target_sources(vgr_drivers PRIVATE
  Scene.h SceneParser.cpp
  BuiltinScenes.h ${CMAKE_CURRENT_BINARY_DIR}/BuiltinSceneTexts.cpp
  ObjectMotion.h ObjectMotion.cpp
  PrintedPattern.h PrintedPattern.cpp
  CarBody.h CarBody.cpp
  WorkerThread.h WorkerThread.cpp
  StereoRenderer.h StereoRenderer.cpp RayEntry.h RayEntry.cpp
  RobotDynamics.h RobotDynamics.cpp
  SimCellCore.h SimCellCore.cpp
  SimFacades.h SimFacades.cpp
  SimCell.h SimCell.cpp)
