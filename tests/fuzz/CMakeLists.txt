# Fuzzing every parser of what the application reads: one check per input (FuzzTargets.h), a
# seed corpus per input under corpus/ made from the real files, a libFuzzer executable per input
# in the fuzz preset, and a replay of each corpus in the release build (label fuzz).
set(VGR_FUZZ_TARGETS scene_json gain_profile_json limits_json cell_file recording_session pcd
    stereo_calibration_yaml hand_eye_calibration_yaml command_line)

if(VGR_FUZZ_ONLY)
  # The fuzz build has no widgets, so the application's two parsers (the cell file and the
  # command line) are compiled here alone, with the built-in cells the cell file refers to.
  include(VgrEmbedJson)
  vgr_embed_json(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/BuiltinCellTexts.cpp
    HEADER app/BuiltinCells.h NAMESPACE vgr::app FUNCTION builtinCellTexts TYPE BuiltinCellText
    FILES
      ${PROJECT_SOURCE_DIR}/resources/cells/paper-tracking.json
      ${PROJECT_SOURCE_DIR}/resources/cells/contour-car.json)
  add_library(vgr_fuzz_app_parsers STATIC
    ${PROJECT_SOURCE_DIR}/app/CellFile.cpp ${PROJECT_SOURCE_DIR}/app/CommandLine.cpp
    ${PROJECT_SOURCE_DIR}/app/CommandLineOptions.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/BuiltinCellTexts.cpp)
  target_compile_definitions(vgr_fuzz_app_parsers PUBLIC VGR_VERSION="${PROJECT_VERSION}")
  target_link_libraries(vgr_fuzz_app_parsers
    PUBLIC vgr::drivers vgr::core Qt6::Core PRIVATE nlohmann_json::nlohmann_json)
  set(app_parsers vgr_fuzz_app_parsers)
else()
  set(app_parsers vgr::app)
endif()

add_library(vgr_fuzz_targets STATIC
  FuzzTargets.h FuzzTargets.cpp FuzzVerdicts.h
  JsonInputChecks.cpp FileInputChecks.cpp CommandLineInputCheck.cpp)
target_link_libraries(vgr_fuzz_targets PUBLIC ${app_parsers} vgr::drivers vgr::core Qt6::Core)
target_include_directories(vgr_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
vgr_set_warnings(vgr_fuzz_targets)

if(VGR_FUZZ_ONLY)
  foreach(target IN LISTS VGR_FUZZ_TARGETS)
    # check function name: scene_json -> checkSceneJson
    string(REPLACE "_" ";" words ${target})
    set(check "check")
    foreach(word IN LISTS words)
      string(SUBSTRING ${word} 0 1 first)
      string(TOUPPER ${first} first)
      string(SUBSTRING ${word} 1 -1 rest)
      string(APPEND check "${first}${rest}")
    endforeach()
    add_executable(fuzz_${target} fuzz_entry.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE VGR_FUZZ_CHECK=${check})
    target_link_libraries(fuzz_${target} PRIVATE vgr_fuzz_targets)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
else()
  add_executable(test_fuzz_corpus_replay test_fuzz_corpus_replay.cpp)
  target_link_libraries(test_fuzz_corpus_replay PRIVATE vgr_fuzz_targets)
  vgr_set_warnings(test_fuzz_corpus_replay)
  foreach(target IN LISTS VGR_FUZZ_TARGETS)
    add_test(NAME test_fuzz_corpus_replay_${target}
      COMMAND test_fuzz_corpus_replay ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(test_fuzz_corpus_replay_${target} PROPERTIES LABELS "fuzz;unit" TIMEOUT 60)
  endforeach()
endif()

vgr_scale_test_timeouts()
