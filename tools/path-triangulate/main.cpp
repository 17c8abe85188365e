// path-triangulate: path-adaptive triangulation of scan paths (SPEC §5).
// Options, method notes and work live in lib/scanpath/cli/mesh_stages.cpp (shared with
// scanpath-mesh, which chains the whole-mesh stages in one process).
#include "scanpath/cli/mesh_stages.hpp"

int main(int argc, char** argv) {
    return scanpath::cli::stage_main(argc, argv, scanpath::cli::path_triangulate_stage());
}
