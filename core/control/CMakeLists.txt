# Sources of core/control, added to vgr::core.
target_sources(vgr_core PRIVATE
  Axis.h Axis.cpp
  PidGains.h PidGains.cpp
  GainProfileJson.h GainProfileJson.cpp
  BuiltinGainProfiles.h
  StepMetrics.h StepMetrics.cpp
  AxisController.h AxisController.cpp
  PoseServo.h PoseServo.cpp
  SafetyLimits.h SafetyLimits.cpp
  SafetyLimitsJson.h SafetyLimitsJson.cpp
  SafetyLimiter.h SafetyLimiter.cpp
  StalenessWatchdog.h StalenessWatchdog.cpp
  TargetLossPolicy.h TargetLossPolicy.cpp
  StepTest.h StepTest.cpp
  RelayAutotuner.h RelayAutotuner.cpp
  PlantModel.h PlantModel.cpp)

# Built-in gain profiles: each JSON file becomes a raw string literal in a generated .cpp, so the
# binary needs no data path. Generated at configure time; editing a profile re-runs configure.
set(VGR_GAIN_PROFILE_FILES
  ${PROJECT_SOURCE_DIR}/resources/gains/default.json
  ${PROJECT_SOURCE_DIR}/resources/gains/paper.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VGR_GAIN_PROFILE_FILES})
set(VGR_GAIN_PROFILE_ENTRIES "")
list(LENGTH VGR_GAIN_PROFILE_FILES VGR_GAIN_PROFILE_COUNT)
foreach(profile_file IN LISTS VGR_GAIN_PROFILE_FILES)
  get_filename_component(profile_name ${profile_file} NAME_WE)
  file(READ ${profile_file} profile_json)
  string(FIND "${profile_json}" ")vgrjson\"" delimiter_clash)
  if(NOT delimiter_clash EQUAL -1)
    message(FATAL_ERROR "${profile_file}: contains the raw-string delimiter )vgrjson\"")
  endif()
  string(APPEND VGR_GAIN_PROFILE_ENTRIES
    "        {\"${profile_name}\", R\"vgrjson(${profile_json})vgrjson\"},\n")
endforeach()
configure_file(BuiltinGainProfiles.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/BuiltinGainProfiles.cpp @ONLY)
target_sources(vgr_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/BuiltinGainProfiles.cpp)
