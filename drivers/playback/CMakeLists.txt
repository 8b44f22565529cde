#Replay of recordings as a camera.
target_sources(vgr_drivers PRIVATE PlaybackCamera.h PlaybackCamera.cpp)
