# PCL for the tests and the benchmark: the app itself uses none of it (its PCD reader and
# writer are its own, tested against files PCL writes), so a missing PCL only skips them.
#
# Debian's PCL config finds VTK with its Qt5 module and lists VTK:: targets in the interface of
# the pcl_* imported targets. A Qt6 process must never load Qt5, and the PCL libraries used here
# do not need VTK at link time, so the VTK entries are removed from every imported pcl_* target.
find_package(PCL 1.13 QUIET COMPONENTS common io filters segmentation search kdtree)
if(NOT PCL_FOUND)
  message(STATUS "PCL 1.13 not found: the PCD interoperability test and vgr-bench are not built")
  return()
endif()

get_directory_property(_vgr_imported IMPORTED_TARGETS)
foreach(_t IN LISTS _vgr_imported)
  if(_t MATCHES "^pcl_")
    get_target_property(_libs ${_t} INTERFACE_LINK_LIBRARIES)
    if(_libs)
      list(FILTER _libs EXCLUDE REGEX "^VTK::|vtk")
      set_target_properties(${_t} PROPERTIES INTERFACE_LINK_LIBRARIES "${_libs}")
    endif()
  endif()
endforeach()
