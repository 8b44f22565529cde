# vgr-stereo-eval: the stereo matcher on a rectified pair, judged against a ground-truth
# disparity map (Middlebury's bad-pixel rates, mean error, time per frame).
add_executable(vgr-stereo-eval main.cpp)
target_link_libraries(vgr-stereo-eval PRIVATE vgr::core opencv_imgcodecs)
vgr_set_warnings(vgr-stereo-eval)
install(TARGETS vgr-stereo-eval RUNTIME DESTINATION bin)
