# vgr-bench: perception against PCL and the memory floor. A benchmark, not a test: it prints a
# table (and JSON with --json FILE) and asserts nothing about time. PCL stays here, out of core.
add_executable(vgr-bench VgrBench.cpp)
vgr_set_warnings(vgr-bench)
target_link_libraries(vgr-bench PRIVATE vgr::core vgr::drivers nlohmann_json::nlohmann_json
  pcl_common pcl_filters pcl_segmentation pcl_search pcl_kdtree)
