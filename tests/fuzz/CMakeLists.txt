# libFuzzer targets (SCANPATH_FUZZ=ON, clang; see docs/robustness.md). The library is built
# with -fsanitize=fuzzer-no-link,address,undefined by the top level; the targets link the
# fuzzer's main. `make fuzz FUZZ_SECONDS=N` (scripts/fuzz) runs each for N seconds.
set(_targets fuzz_points fuzz_path_stream fuzz_ply fuzz_triangulate fuzz_mesh_stages)
foreach(_t ${_targets})
  add_executable(${_t} ${_t}.cpp)
  target_link_libraries(${_t} PRIVATE scanpath::core scanpath_flags)
  target_link_options(${_t} PRIVATE -fsanitize=fuzzer)
endforeach()
