# Fuzzing the EGM decoders. The release build replays a seeded mutation corpus (label fuzz);
# the fuzz preset (clang, libFuzzer) builds fuzz_egm_parser alone.
add_library(egm_fuzz_target STATIC EgmFuzzTarget.h EgmFuzzTarget.cpp SeedCorpus.h SeedCorpus.cpp)
target_link_libraries(egm_fuzz_target PUBLIC vgr::egm_codec)
vgr_set_warnings(egm_fuzz_target)

if(VGR_FUZZ_ONLY)
  add_executable(fuzz_egm_parser fuzz_egm_parser.cpp)
  target_link_libraries(fuzz_egm_parser PRIVATE egm_fuzz_target)
  target_compile_options(fuzz_egm_parser PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_egm_parser PRIVATE -fsanitize=fuzzer)
  # The seeds as files, for libFuzzer's corpus directory.
  add_executable(egm_fuzz_seeds write_seeds.cpp)
  target_link_libraries(egm_fuzz_seeds PRIVATE egm_fuzz_target)
endif()

add_executable(test_egm_fuzz_corpus test_egm_fuzz_corpus.cpp)
target_link_libraries(test_egm_fuzz_corpus PRIVATE egm_fuzz_target)
vgr_set_warnings(test_egm_fuzz_corpus)
add_test(NAME test_egm_fuzz_corpus COMMAND test_egm_fuzz_corpus 200000 1)
set_tests_properties(test_egm_fuzz_corpus PROPERTIES LABELS "fuzz;unit" TIMEOUT 120)

vgr_scale_test_timeouts()
