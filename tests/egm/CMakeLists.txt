# EGM tests: the wire format, the protocol rules, the driver against the virtual controller over
# loopback UDP (with every fault of the fault-injecting path), and the fuzz corpus replay.
add_executable(test_egm_codec test_egm_codec.cpp)
target_link_libraries(test_egm_codec PRIVATE vgr::drivers Qt6::Test)
set_target_properties(test_egm_codec PROPERTIES AUTOMOC ON)
vgr_set_warnings(test_egm_codec)
add_test(NAME test_egm_codec COMMAND test_egm_codec)
set_tests_properties(test_egm_codec PROPERTIES LABELS unit TIMEOUT 60)

add_library(egm_loopback_rig STATIC LoopbackRig.h LoopbackRig.cpp)
target_link_libraries(egm_loopback_rig PUBLIC vgr::drivers)
vgr_set_warnings(egm_loopback_rig)

add_executable(test_egm_loopback test_egm_loopback.cpp)
target_link_libraries(test_egm_loopback PRIVATE egm_loopback_rig Qt6::Test)
set_target_properties(test_egm_loopback PROPERTIES AUTOMOC ON)
vgr_set_warnings(test_egm_loopback)
add_test(NAME test_egm_loopback COMMAND test_egm_loopback)
set_tests_properties(test_egm_loopback PROPERTIES LABELS "integration;threads" TIMEOUT 120)

add_executable(test_egm_faults test_egm_faults.cpp)
target_link_libraries(test_egm_faults PRIVATE egm_loopback_rig Qt6::Test)
set_target_properties(test_egm_faults PROPERTIES AUTOMOC ON)
vgr_set_warnings(test_egm_faults)
foreach(row clean loss1 loss10 loss30 burst100ms delay20ms duplicates reorder truncated bitflip
    oversized wrongfields stranger controller2s)
  add_test(NAME test_egm_faults_${row} COMMAND test_egm_faults faultMatrix:${row})
  set_tests_properties(test_egm_faults_${row} PROPERTIES LABELS "integration;threads" TIMEOUT 60)
endforeach()
add_subdirectory(fuzz)

# vgr-egm-bench: the driver's reply latency against a bare echo on the same loopback. A
# benchmark run by hand (README), not a ctest test.
add_executable(vgr-egm-bench EgmReplyBench.cpp)
target_link_libraries(vgr-egm-bench PRIVATE egm_loopback_rig)
vgr_set_warnings(vgr-egm-bench)

vgr_scale_test_timeouts()
