# drivers/egm: ABB Externally Guided Motion. The wire format (egm.proto, its codec and the
# malformed variants the fault path sends) is its own small library that needs only Eigen and
# protobuf, which the EGM fuzzer links; the driver and the virtual controller go into
# vgr::drivers.
find_package(Protobuf REQUIRED)

add_library(vgr_egm_codec STATIC)
add_library(vgr::egm_codec ALIAS vgr_egm_codec)
vgr_set_warnings(vgr_egm_codec)
target_sources(vgr_egm_codec PRIVATE
  egm.proto
  EgmMessages.h EgmCodec.cpp
  sim/MalformedReports.h sim/MalformedReports.cpp)
protobuf_generate(TARGET vgr_egm_codec LANGUAGE cpp PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(vgr_egm_codec
  PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(vgr_egm_codec PUBLIC Eigen3::Eigen PRIVATE protobuf::libprotobuf)

target_link_libraries(vgr_drivers PUBLIC vgr::egm_codec)
target_sources(vgr_drivers PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/UdpSocket.h ${CMAKE_CURRENT_SOURCE_DIR}/UdpSocket.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/EgmSettings.h ${CMAKE_CURRENT_SOURCE_DIR}/EgmSettings.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/EgmGuidance.h ${CMAKE_CURRENT_SOURCE_DIR}/EgmGuidance.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/EgmDriver.h ${CMAKE_CURRENT_SOURCE_DIR}/EgmDriver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/FaultyChannel.h ${CMAKE_CURRENT_SOURCE_DIR}/sim/FaultyChannel.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/VirtualController.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/VirtualController.cpp)
