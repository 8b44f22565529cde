# vgr::ui: widgets. Uses core, Qt and VTK; never a concrete driver.
add_library(vgr_ui STATIC)
add_library(vgr::ui ALIAS vgr_ui)
vgr_set_warnings(vgr_ui)
set_target_properties(vgr_ui PROPERTIES AUTOMOC ON)
target_link_libraries(vgr_ui
  PUBLIC vgr::core Qt6::Widgets Qt6::OpenGLWidgets Qt6::Charts)
target_sources(vgr_ui PRIVATE
  UiPlaceholder.cpp)
