// scanpath-mesh: path-triangulate, feature-graph and trim-boundary in one process (the mesh
// handed on in memory instead of as PLY text); what scan2mesh runs after bend-detect.
#include "scanpath/cli/mesh_stages.hpp"

int main(int argc, char** argv) {
    using namespace scanpath::cli;
    ToolInfo info;
    info.name = "scanpath-mesh";
    info.purpose = "Run the whole-mesh stages path-triangulate, feature-graph and trim-boundary "
                   "in one process: the same output bytes as their pipe, without writing and "
                   "parsing the mesh between them";
    info.example = "scanpath-split scan.xyz --plate auto | tds-reduce | path-filter | "
                   "bend-detect | scanpath-mesh path-triangulate ::: feature-graph "
                   "--report fg.json ::: trim-boundary --boundary outline.txt -o part.ply";
    info.memory = Memory::WholeInput;
    info.notes =
        "Each STAGE takes exactly the options of the tool of that name (see its --help) and\n"
        "logs, reports (--report) and fails under that name. The stages run in the order\n"
        "path-triangulate, feature-graph, trim-boundary; any of them may be left out (a chain\n"
        "may start at feature-graph, reading a mesh stream). Only the first stage reads INPUT\n"
        "(a file or stdin); the last writes its output (-o FILE or stdout); an earlier stage\n"
        "writes its mesh stream only when given -o FILE (what the pipe would have carried, byte\n"
        "for byte). All options are parsed before any work, so a usage error in any stage\n"
        "exits 2 at once; a failing stage stops the chain with its exit status and nothing\n"
        "is written to the final output.";
    return chain_main(argc, argv, info,
                      {path_triangulate_stage(), feature_graph_stage(), trim_boundary_stage()});
}
