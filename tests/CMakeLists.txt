find_package(Catch2 REQUIRED)
include(Catch)

# All unit and property tests in one binary (tests/unit/**/*_test.cpp, tests/property/*_test.cpp).
file(GLOB_RECURSE _test_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/property/*_test.cpp)
file(GLOB_RECURSE _support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(scanpath_tests main_test.cpp ${_test_sources} ${_support_sources})
target_link_libraries(scanpath_tests PRIVATE scanpath::core scanpath_flags Catch2::Catch2 CGAL::CGAL)
target_include_directories(scanpath_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(scanpath_tests PRIVATE
  SCANPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SCANPATH_BINARY_DIR="${PROJECT_BINARY_DIR}")
catch_discover_tests(scanpath_tests TEST_SPEC "~[slow]" PROPERTIES LABELS unit)
add_test(NAME slow_tests COMMAND scanpath_tests "[slow]")
set_tests_properties(slow_tests PROPERTIES LABELS slow)

# Golden tests: testdata/<tool>/<case>/cmd, one ctest per case.
file(GLOB _golden_cmds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/testdata/*/*/cmd)
foreach(_cmd ${_golden_cmds})
  get_filename_component(_case_dir ${_cmd} DIRECTORY)
  get_filename_component(_case ${_case_dir} NAME)
  get_filename_component(_tool_dir ${_case_dir} DIRECTORY)
  get_filename_component(_tool ${_tool_dir} NAME)
  if(_tool STREQUAL "pipelines")
    continue()
  endif()
  add_test(NAME golden/${_tool}/${_case}
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/run-golden.sh ${_tool} ${_case_dir})
  set_tests_properties(golden/${_tool}/${_case} PROPERTIES LABELS golden
    ENVIRONMENT "SCANPATH_BIN=${PROJECT_BINARY_DIR}")
endforeach()
file(GLOB _pipeline_runs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/testdata/pipelines/*/run.sh)
foreach(_run ${_pipeline_runs})
  get_filename_component(_case_dir ${_run} DIRECTORY)
  get_filename_component(_case ${_case_dir} NAME)
  add_test(NAME golden/pipelines/${_case}
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/run-pipeline-golden.sh ${_case_dir})
  set_tests_properties(golden/pipelines/${_case} PROPERTIES LABELS golden
    ENVIRONMENT "SCANPATH_BIN=${PROJECT_BINARY_DIR}")
endforeach()

# Interop: gmt must read our path streams and see the same segments.
find_program(GMT_EXE gmt)
if(GMT_EXE)
  add_test(NAME interop/gmt COMMAND ${PROJECT_SOURCE_DIR}/tests/interop/gmt_roundtrip.sh)
  set_tests_properties(interop/gmt PROPERTIES LABELS interop
    ENVIRONMENT "SCANPATH_BIN=${PROJECT_BINARY_DIR};SCANPATH_SOURCE=${PROJECT_SOURCE_DIR}")
endif()

# Interop: FreeCAD and OpenCASCADE read surface-fit's IGES and STEP (each skipped when absent).
add_test(NAME interop/cad_readers COMMAND ${PROJECT_SOURCE_DIR}/tests/interop/cad_readers.sh)
set_tests_properties(interop/cad_readers PROPERTIES LABELS interop
  ENVIRONMENT "SCANPATH_BIN=${PROJECT_BINARY_DIR}")

add_test(NAME cli/common_behaviour COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/common_behaviour.sh)
set_tests_properties(cli/common_behaviour PROPERTIES LABELS cli ENVIRONMENT "SCANPATH_BIN=${PROJECT_BINARY_DIR}")
# Robustness (docs/robustness.md): the hostile corpus against every tool, faults mid-run,
# the threaded stages at 1, 2 and 8 threads.
add_test(NAME cli/hostile COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/hostile.sh)
set_tests_properties(cli/hostile PROPERTIES LABELS "cli;heavy" TIMEOUT 1500
  ENVIRONMENT "SCANPATH_BIN=${PROJECT_BINARY_DIR}")
add_test(NAME cli/faults COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/faults.sh)
set_tests_properties(cli/faults PROPERTIES LABELS cli TIMEOUT 900
  ENVIRONMENT "SCANPATH_BIN=${PROJECT_BINARY_DIR}")
add_test(NAME cli/threads COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/threads.sh)
set_tests_properties(cli/threads PROPERTIES LABELS "cli;heavy" TIMEOUT 900
  ENVIRONMENT "SCANPATH_BIN=${PROJECT_BINARY_DIR}")
add_test(NAME cli/path_chain COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/path_chain.sh)
set_tests_properties(cli/path_chain PROPERTIES LABELS cli
  ENVIRONMENT "SCANPATH_BIN=${PROJECT_BINARY_DIR};SCANPATH_SOURCE=${PROJECT_SOURCE_DIR}")
add_test(NAME cli/mesh_chain COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/mesh_chain.sh)
set_tests_properties(cli/mesh_chain PROPERTIES LABELS cli
  ENVIRONMENT "SCANPATH_BIN=${PROJECT_BINARY_DIR};SCANPATH_SOURCE=${PROJECT_SOURCE_DIR}")

# Batch runs over a folder (GNU parallel), one corrupt file among ten.
find_program(PARALLEL_EXE parallel)
if(PARALLEL_EXE)
  add_test(NAME batch/ten-scans COMMAND ${PROJECT_SOURCE_DIR}/tests/batch/run.sh)
  set_tests_properties(batch/ten-scans PROPERTIES LABELS batch
    ENVIRONMENT "SCANPATH_BIN=${PROJECT_BINARY_DIR}")
endif()
