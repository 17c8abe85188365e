// mesh_info.hpp: the figures mesh-info prints for one mesh — counts, edges by tag, area,
// bounding box, boundary loops, TAC and ABN energies, defects.
//
// Input:   a MeshData (our PLY or any mesh read by mesh::read_mesh_any).
// Output:  MeshInfo; as text ("name: value" lines, one figure per line, fixed order) or as
//          ordered JSON. Numbers in shortest round-trip form.
// Definitions: mesh/curvature.hpp (TAC over interior vertices, SPEC §5.4; ABN over interior
//          edges), mesh/mesh_metrics.hpp (boundary, defects). Edge tags come from the mesh's
//          edge element; a face edge without a tag is "other".
// Memory:  whole mesh; O(F log F) time (TAC triple search aside).
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/io/json.hpp"
#include "scanpath/mesh/curvature.hpp"
#include "scanpath/mesh/mesh_metrics.hpp"

#include <string>

namespace scanpath {

struct MeshInfo {
    std::size_t vertices = 0, faces = 0;
    std::size_t inf_vertices = 0, feature_upper = 0, feature_lower = 0, steiner_vertices = 0;
    std::size_t edges = 0; // distinct face edges
    std::size_t edges_path = 0, edges_inf = 0, edges_feature = 0, edges_boundary_tag = 0;
    std::size_t edges_other = 0, tagged_not_in_faces = 0;
    double area = 0;
    mesh::BoundingBox bbox;
    std::size_t boundary_edges = 0, boundary_loops = 0, boundary_open_chains = 0;
    double boundary_length = 0, boundary_open_length = 0;
    mesh::TacResult tac;
    mesh::AbnResult abn;
    mesh::MeshDefects defects;
    long long euler = 0; // V - E + F (isolated vertices included)
};

MeshInfo compute_mesh_info(const MeshData& mesh);
std::string mesh_info_text(const MeshInfo& info);
io::Json mesh_info_json(const MeshInfo& info);

} // namespace scanpath
