# The randomized scene campaign (tools/campaign): the generator's scenes are valid, and a fixed
# set of scenes runs headless and passes or fails as expected-failures.txt says.
foreach(name campaign_scene_generator campaign_judge)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE vgr_campaign Qt6::Test)
  set_target_properties(test_${name} PROPERTIES AUTOMOC ON)
  vgr_set_warnings(test_${name})
  add_test(NAME test_${name} COMMAND test_${name})
  set_tests_properties(test_${name} PROPERTIES LABELS unit TIMEOUT 120)
endforeach()

# The fixed set: 40 scenes of seed 2026, two runs at a time. A scene listed in
# expected-failures.txt must fail on its listed criterion, every other scene must pass: a listed
# scene that starts passing fails the test, so the list stays what fails today.
set(VGR_CAMPAIGN_SCENES 40)
set(VGR_CAMPAIGN_SEED 2026)
set(VGR_CAMPAIGN_DURATION_S 6)
add_test(NAME test_campaign_fixed_set
  COMMAND vgr-campaign --scenes ${VGR_CAMPAIGN_SCENES} --seed ${VGR_CAMPAIGN_SEED}
    --duration ${VGR_CAMPAIGN_DURATION_S} --jobs 2
    --out ${CMAKE_CURRENT_BINARY_DIR}/fixed-set
    --report ${CMAKE_CURRENT_BINARY_DIR}/fixed-set/campaign.json
    --expected-failures ${CMAKE_CURRENT_SOURCE_DIR}/expected-failures.txt)
# Two runs at a time use both cores: ctest must not run another test beside it. The limit is
# for a hang: the set took 261 s of CPU (so about 2.5 minutes on two free cores) and 598 s of
# wall on two cores shared with other builds and runs (load 8 to 13).
# Label threads: a car scene starts the renderer's helper thread in its run.
set_tests_properties(test_campaign_fixed_set PROPERTIES LABELS "campaign;integration;threads"
  TIMEOUT 2700 RUN_SERIAL TRUE)

vgr_scale_test_timeouts()
