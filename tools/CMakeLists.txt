# Stand-alone tools that ship with the application.
add_subdirectory(egm-sim)
add_subdirectory(stereo-eval)
add_subdirectory(campaign)
