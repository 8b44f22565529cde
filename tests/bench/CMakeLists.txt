# opencv_contrib's WLS filter and census matchers as whole stereo steps, judged against ours by
# vgr-bench --stereo (ContribStereoSteps.h), and the test of their conversions. Only the bench
# and this test link opencv_ximgproc and opencv_stereo; the product does not.
find_package(OpenCV 4 REQUIRED COMPONENTS ximgproc stereo)
add_library(vgr_bench_contrib_stereo STATIC ContribStereoSteps.h ContribStereoSteps.cpp)
vgr_set_warnings(vgr_bench_contrib_stereo)
target_link_libraries(vgr_bench_contrib_stereo PUBLIC vgr::core
  PRIVATE opencv_ximgproc opencv_stereo)
add_executable(test_bench_contrib_stereo_steps test_bench_contrib_stereo_steps.cpp)
vgr_set_warnings(test_bench_contrib_stereo_steps)
target_link_libraries(test_bench_contrib_stereo_steps PRIVATE vgr_bench_contrib_stereo
  vgr_stereo_test_pairs opencv_imgproc Qt6::Test)
add_test(NAME test_bench_contrib_stereo_steps COMMAND test_bench_contrib_stereo_steps)
set_tests_properties(test_bench_contrib_stereo_steps PROPERTIES LABELS unit TIMEOUT 120)

# vgr-bench: perception against the memory floor and against OpenCV and PCL peers. A benchmark,
# not a test: it prints a table (and JSON with --json FILE); its exit code checks the targets
# followed, the agreement of alternatives and how perception scales with the pixel count, never
# an absolute time (README.md). PCL's segmentation stays here, out of the app.
if(NOT PCL_FOUND)
  return()
endif()
add_executable(vgr-bench
  VgrBench.cpp
  BenchStats.h BenchStats.cpp
  BenchFrames.h BenchFrames.cpp
  BenchRows.h BenchRows.cpp
  PeerSegmentation.h PeerSegmentation.cpp PclPeer.cpp
  StageRows.h StageRows.cpp
  StereoRows.h StereoRows.cpp
  PcdRows.h PcdRows.cpp
  BandPassAlternatives.h BandPassAlternatives.cpp
  HistogramSelector.h HistogramSelector.cpp)
vgr_set_warnings(vgr-bench)
target_link_libraries(vgr-bench PRIVATE vgr::core vgr::drivers vgr_bench_contrib_stereo
  nlohmann_json::nlohmann_json pcl_common pcl_io pcl_filters pcl_segmentation pcl_search
  pcl_kdtree)

vgr_scale_test_timeouts()
