# Benchmark helpers (scripts/bench.d/tri.sh): a path-stream generator and the CGAL CDT peer.
add_executable(bench-gen-paths gen_paths.cpp)
target_link_libraries(bench-gen-paths PRIVATE scanpath::core scanpath_flags)
add_executable(cgal_cdt cgal_cdt.cpp)
target_link_libraries(cgal_cdt PRIVATE scanpath::core scanpath_flags CGAL::CGAL)
# Our triangle tree next to CGAL's AABB_tree (scripts/bench.d/aabb.sh).
add_executable(aabb_cgal aabb_cgal.cpp)
target_link_libraries(aabb_cgal PRIVATE scanpath::core scanpath_flags CGAL::CGAL)
# Our PLY reader next to OpenMesh's (scripts/bench.d/ply.sh).
add_executable(ply_read ply_read.cpp)
target_link_libraries(ply_read PRIVATE scanpath::core scanpath_flags)
