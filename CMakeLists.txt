cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's config looks for MPI::MPI_C.
# HOMEPAGE_URL is the one place of the project's address: the AppStream metainfo, its screenshot
# and the package's Homepage field default to it (VGR_HOMEPAGE_URL, packaging/cmake/VgrPackage).
project(vgr-operator VERSION 0.1.0 HOMEPAGE_URL "https://vgr-operator.org" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/packaging/cmake)
include(VgrWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The fuzz preset (clang, libFuzzer) builds the parsers' libraries and one fuzzer per input the
# application reads (tests/fuzz, tests/egm/fuzz); no widgets, no application, no test suite.
option(VGR_FUZZ_ONLY "Build only the parsers and their libFuzzer targets (the fuzz preset)" OFF)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
if(VGR_FUZZ_ONLY)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
  add_subdirectory(core)
  add_subdirectory(drivers)
  add_subdirectory(tests/egm/fuzz)
  add_subdirectory(tests/fuzz)
  return()
endif()
# Qt6 before PCL (tests/): PCL's config pulls in VTK's Qt5 module, whose versionless Qt:: targets
# would otherwise clash with Qt6's.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Concurrent Test LinguistTools)

enable_testing()

add_subdirectory(core)
add_subdirectory(drivers)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(tools)
include(VgrPackage)  # install layout, man page, cpack DEB
add_subdirectory(tests)
