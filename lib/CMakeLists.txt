# scanpath_core: every module under lib/scanpath/ (core, io, cli, geom, mesh, stages, ...).
file(GLOB_RECURSE _core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scanpath/*.cpp)
add_library(scanpath_core STATIC ${_core_sources})
add_library(scanpath::core ALIAS scanpath_core)
target_include_directories(scanpath_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(scanpath_core
  PUBLIC fmt::fmt spdlog::spdlog CLI11::CLI11 Eigen3::Eigen OpenMeshCore Threads::Threads
  PRIVATE scanpath_flags CGAL::CGAL)
target_compile_definitions(scanpath_core PUBLIC SCANPATH_VERSION="${PROJECT_VERSION}"
  _USE_MATH_DEFINES)
