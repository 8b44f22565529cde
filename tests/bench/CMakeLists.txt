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
target_link_libraries(vgr-bench PRIVATE vgr::core vgr::drivers nlohmann_json::nlohmann_json
  pcl_common pcl_io pcl_filters pcl_segmentation pcl_search pcl_kdtree)
