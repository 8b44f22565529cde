# The stereo camera: its settings and URI, the capture through OpenCV's videoio, and the
# driver (facade and worker) running core/stereo's pipeline.
target_sources(vgr_drivers PRIVATE
  StereoCameraSettings.h StereoCameraSettings.cpp
  StereoCapture.h StereoCapture.cpp
  StereoCamera.h StereoCamera.cpp)
target_link_libraries(vgr_drivers PRIVATE opencv_videoio)
