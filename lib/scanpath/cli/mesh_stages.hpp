// mesh_stages.hpp: the whole-mesh tools as MeshStage units (cli/tool_main.hpp).
//
// path_triangulate_stage (path stream in), feature_graph_stage and trim_boundary_stage (mesh
// stream in): each tool's main is stage_main(argc, argv, X_stage()); scanpath-mesh chains
// them in one process with chain_main, the mesh handed on in memory.
#pragma once

#include "scanpath/cli/tool_main.hpp"

namespace scanpath::cli {

MeshStage path_triangulate_stage();
MeshStage feature_graph_stage();
MeshStage trim_boundary_stage();

} // namespace scanpath::cli
