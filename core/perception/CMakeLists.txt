# Sources of core/perception, added to vgr::core.
target_sources(vgr_core PRIVATE
  PerceptionConfig.h PerceptionConfig.cpp
  PerceptionConfigJson.h PerceptionConfigJson.cpp
  TargetObservation.h TargetObservation.cpp
  CloudPreprocessor.h CloudPreprocessor.cpp
  RowRuns.h RowRuns.cpp
  RunLengthLabeller.h RunLengthLabeller.cpp
  BlobAnalyzer.h BlobAnalyzer.cpp
  SurfaceSampler.h SurfaceSampler.cpp
  SurfaceMeasurer.h SurfaceMeasurer.cpp
  TargetMotionFilter.h TargetMotionFilter.cpp
  TargetAssociator.h TargetAssociator.cpp
  OutlineWholeness.h OutlineWholeness.cpp
  PartialViewLocator.h PartialViewLocator.cpp
  SquareOutline.h SquareOutline.cpp
  ImageReacquirer.h ImageReacquirer.cpp
  TargetTracker.h TargetTracker.cpp TargetTrackerInImage.cpp
  TargetTrackerPartialView.cpp
  TargetTrackerYaw.cpp
  YawRateFit.h YawRateFit.cpp)
