# Recording formats: organized PCD, PNG images, JSON lines.
target_sources(vgr_core PRIVATE
  PcdHeader.h PcdHeader.cpp
  PcdFile.h PcdFile.cpp
  RecordingWriter.h RecordingWriter.cpp
  SessionRecorder.h
  PlaybackTransport.h
  LiveRecorder.h LiveRecorder.cpp

  RecordingSessionFile.h RecordingSessionFile.cpp)
target_link_libraries(vgr_core PRIVATE opencv_imgcodecs)
