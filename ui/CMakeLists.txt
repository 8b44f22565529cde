# vgr::ui: widgets. Uses core, Qt and VTK; never a concrete driver.
# VTK's Qt module on Debian is built for Qt5, so the cloud view renders VTK off screen and
# paints the pixels itself: only the Qt-free VTK modules below are linked.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms FiltersSources RenderingCore RenderingOpenGL2
  RenderingAnnotation RenderingFreeType)

add_library(vgr_ui STATIC)
add_library(vgr::ui ALIAS vgr_ui)
vgr_set_warnings(vgr_ui)
set_target_properties(vgr_ui PROPERTIES AUTOMOC ON)
target_link_libraries(vgr_ui
  PUBLIC vgr::core Qt6::Widgets Qt6::Charts
  PRIVATE
    Qt6::Concurrent opencv_aruco
    VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms VTK::FiltersSources
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::RenderingFreeType)
target_sources(vgr_ui PRIVATE
  Theme.h Theme.cpp
  UiSettings.h UiSettings.cpp
  ImageOverlay.h ImageOverlay.cpp
  ImageView.h ImageView.cpp
  CloudScene.h CloudScene.cpp
  PickAnchor.h PickAnchor.cpp
  CloudRenderer.h CloudRenderer.cpp
  CloudView.h CloudView.cpp
  ModeBar.h ModeBar.cpp
  SelectionFeedback.h SelectionFeedback.cpp
  StopKeyFilter.h StopKeyFilter.cpp
  LoopStatusBar.h LoopStatusBar.cpp
  RecordControls.h RecordControls.cpp
  PlaybackBar.h PlaybackBar.cpp
  GainTable.h GainTable.cpp
  StepChart.h StepChart.cpp
  StepRunCsv.h StepRunCsv.cpp
  StepTestPanel.h StepTestPanel.cpp
  AutotunePanel.h AutotunePanel.cpp
  TuningPanel.h TuningPanel.cpp
  DriverDialog.h DriverDialog.cpp
  CellMenu.h CellMenu.cpp
  Languages.h Languages.cpp
  LanguageMenu.h LanguageMenu.cpp
  ObservationView.h ObservationView.cpp
  CalibrationBoardEditor.h CalibrationBoardEditor.cpp
  CoverageBars.h CoverageBars.cpp
  SampleThumbnails.h SampleThumbnails.cpp
  BoardPreview.h BoardPreview.cpp
  LiveBoardView.h LiveBoardView.cpp
  StereoCalibrationDialog.h StereoCalibrationDialog.cpp
  HandEyeSolutionTable.h HandEyeSolutionTable.cpp
  HandEyeCalibrationDialog.h HandEyeCalibrationDialog.cpp
  DisparityImage.h DisparityImage.cpp
  FittedImage.h FittedImage.cpp
  StereoMatcherForm.h StereoMatcherForm.cpp
  StereoTab.h StereoTab.cpp
  MainWindow.h MainWindow.cpp)
# The tool bar and transport icons (SVG), as :/icons/NAME.svg; Qt's SVG icon engine plugin
# (libqt6svg6, loaded at run time) draws them.
qt_add_resources(vgr_ui vgr_ui_icons PREFIX /icons BASE icons FILES
  icons/band-pass.svg icons/candidates.svg icons/prediction.svg icons/axes.svg
  icons/fit-image.svg icons/reset-cloud.svg icons/record.svg
  icons/play.svg icons/pause.svg icons/step-forward.svg icons/step-back.svg)
# VTK's object factories (the OpenGL2 render window, FreeType text) register at start-up.
vtk_module_autoinit(TARGETS vgr_ui MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
