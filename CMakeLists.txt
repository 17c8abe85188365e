cmake_minimum_required(VERSION 3.21)
project(scanpath VERSION 0.1.0 LANGUAGES CXX)

option(SCANPATH_BUILD_TESTS "Build unit, property and golden tests" ${PROJECT_IS_TOP_LEVEL})
option(SCANPATH_DEVELOPER "Extra warnings, warnings as errors" OFF)
set(SCANPATH_SANITIZERS "" CACHE STRING "List, e.g. address;undefined")
message(STATUS "scanpath: SCANPATH_BUILD_TESTS=${SCANPATH_BUILD_TESTS}")
message(STATUS "scanpath: SCANPATH_DEVELOPER=${SCANPATH_DEVELOPER}")
message(STATUS "scanpath: SCANPATH_SANITIZERS=${SCANPATH_SANITIZERS}")

set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
message(STATUS "scanpath: CMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}")

add_library(scanpath_flags INTERFACE)
target_compile_features(scanpath_flags INTERFACE cxx_std_17)
target_compile_options(scanpath_flags INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic -Wshadow -ffp-contract=off>
  $<$<AND:$<BOOL:${SCANPATH_DEVELOPER}>,$<CXX_COMPILER_ID:GNU,Clang,AppleClang>>:-Werror>)
if(SCANPATH_SANITIZERS)
  list(JOIN SCANPATH_SANITIZERS "," _san)
  target_compile_options(scanpath_flags INTERFACE -fsanitize=${_san} -fno-omit-frame-pointer)
  target_link_options(scanpath_flags INTERFACE -fsanitize=${_san})
endif()

find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(lib)

# One executable per folder tools/<name>/main.cpp.
file(GLOB _tool_dirs CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/tools/*)
set(SCANPATH_TOOLS "")
foreach(_dir ${_tool_dirs})
  if(EXISTS ${_dir}/main.cpp)
    get_filename_component(_name ${_dir} NAME)
    add_executable(${_name} ${_dir}/main.cpp)
    target_link_libraries(${_name} PRIVATE scanpath::core scanpath_flags)
    install(TARGETS ${_name} RUNTIME DESTINATION bin)
    list(APPEND SCANPATH_TOOLS ${_name})
  endif()
endforeach()
# scanpath-paths: the four streaming path stages in one process (their main.cpp without main())
target_sources(scanpath-paths PRIVATE tools/scanpath-paths/scanpath_split.cpp
  tools/scanpath-paths/tds_reduce.cpp tools/scanpath-paths/path_filter.cpp
  tools/scanpath-paths/bend_detect.cpp)
message(STATUS "scanpath: tools ${SCANPATH_TOOLS}")
install(PROGRAMS scripts/scan2mesh DESTINATION bin OPTIONAL)

if(SCANPATH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
