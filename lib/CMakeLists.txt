# scanpath_core: every module under lib/scanpath/ (core, io, cli, geom, mesh, stages, ...).
file(GLOB_RECURSE _core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scanpath/*.cpp)
# The one file that includes CGAL (the exact predicates' fallback) is built on its own: CGAL's
# compile options (-frounding-math, for its interval arithmetic) stay with it instead of
# keeping the compiler from folding constants in every other file.
set(_cgal_sources ${CMAKE_CURRENT_SOURCE_DIR}/scanpath/geom/predicates.cpp)
list(REMOVE_ITEM _core_sources ${_cgal_sources})
add_library(scanpath_cgal OBJECT ${_cgal_sources})
target_include_directories(scanpath_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scanpath_cgal PRIVATE scanpath_flags CGAL::CGAL)
set_target_properties(scanpath_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(scanpath_core STATIC ${_core_sources} $<TARGET_OBJECTS:scanpath_cgal>)
# what those objects need at link time (GMP, MPFR), without CGAL's compile options
get_target_property(_cgal_link CGAL::CGAL INTERFACE_LINK_LIBRARIES)
add_library(scanpath::core ALIAS scanpath_core)
target_include_directories(scanpath_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(scanpath_core
  PUBLIC fmt::fmt spdlog::spdlog CLI11::CLI11 Eigen3::Eigen OpenMeshCore Threads::Threads
  PRIVATE scanpath_flags ${_cgal_link})
target_compile_definitions(scanpath_core PUBLIC SCANPATH_VERSION="${PROJECT_VERSION}"
  _USE_MATH_DEFINES)
