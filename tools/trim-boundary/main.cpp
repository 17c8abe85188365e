// trim-boundary: remove the triangles outside the object and extract its boundary (SPEC §7).
// Options, method notes and work live in lib/scanpath/cli/mesh_stages.cpp (shared with
// scanpath-mesh, which chains the whole-mesh stages in one process).
#include "scanpath/cli/mesh_stages.hpp"

int main(int argc, char** argv) {
    return scanpath::cli::stage_main(argc, argv, scanpath::cli::trim_boundary_stage());
}
