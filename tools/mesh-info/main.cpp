// mesh-info: counts, area, boundary, curvature energies and defects of a mesh.
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/mesh/openmesh_io.hpp"
#include "scanpath/stages/mesh_info.hpp"

int main(int argc, char** argv) {
    using namespace scanpath;
    bool json = false;
    cli::ToolInfo info;
    info.name = "mesh-info";
    info.purpose = "Print a mesh's vertices, faces, edges by tag, area, bounding box, boundary "
                   "loops, TAC and ABN energies and defect counts";
    info.example = "mesh-info mesh.ply --json | grep tac";
    info.memory = cli::Memory::WholeInput;
    info.notes =
        "Input: our PLY mesh stream (file or stdin) or, by file name, any mesh OpenMesh reads\n"
        "(.off .obj .stl, binary .ply); polygons are fan-triangulated, non-manifold faces kept.\n"
        "Edges: the distinct face edges, by the tag of the mesh's edge element (path, inf,\n"
        "feature, boundary; untagged = other). Area and boundary length are 3D.\n"
        "TAC (SPEC 5.4): sum over interior vertices (all incident edges shared by two\n"
        "consistently oriented faces, one fan) of K+ + K-, K = 2pi - sum of face angles,\n"
        "K+ = 2pi - sum of the angles at v of the convex hull of v's star (0 when v is not a\n"
        "hull vertex), K- = K+ - K. ABN: sum over edges with two faces of the angle between the\n"
        "two face normals (radians); 'untagged' leaves out path, inf and feature edges.\n"
        "Defects: degenerate faces (repeated index or area <= 1e-12 x bbox diagonal^2),\n"
        "duplicate faces, non-manifold edges (> 2 faces) and vertices (> 1 fan), edges used\n"
        "twice in one direction.";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_flag("--json", json, "Print the figures as JSON instead of text");
        },
        [&](cli::Context& ctx) {
            MeshData m = ctx.common.input == "-" ? io::read_ply(ctx.input())
                                                 : mesh::read_mesh_any(ctx.common.input);
            const MeshInfo mi = compute_mesh_info(m);
            ctx.report["mesh_info"] = mesh_info_json(mi);
            if (json)
                ctx.output().write(mesh_info_json(mi).dump() + "\n");
            else
                ctx.output().write(mesh_info_text(mi));
        });
}
