# Sources of core/calibration, added to vgr::core: calibration boards and their detection, stereo
# calibration and its YAML file, camera-to-flange (hand-eye) calibration and its robot poses.
target_sources(vgr_core PRIVATE
  CalibrationBoard.h CalibrationBoard.cpp
  BoardDetector.h BoardDetector.cpp
  StereoCalibrator.h StereoCalibrator.cpp
  StereoCalibrationFile.h StereoCalibrationFile.cpp
  StereoImageSet.h StereoImageSet.cpp
  HandEyeCalibrator.h HandEyeCalibrator.cpp
  HandEyePoseGenerator.h HandEyePoseGenerator.cpp
  CalibrationMove.h CalibrationMove.cpp
  HandEyeCalibrationFile.h HandEyeCalibrationFile.cpp
  SampleCoverage.h SampleCoverage.cpp
  HandEyeSampling.h HandEyeSampling.cpp
  StereoSampleSet.h StereoSampleSet.cpp)
# ChArUco detection (opencv-contrib) and reading the images of a calibration folder.
target_link_libraries(vgr_core PRIVATE opencv_aruco opencv_imgcodecs)
