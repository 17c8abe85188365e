// mesh_metrics.hpp: size, shape and sanity figures of a triangle mesh (what mesh-info prints).
//
// triangle_area   half the norm of the cross product (3D area, input units²).
// boundary_loops  chains the boundary edges (exactly one incident face) head to tail along
//                 the faces' orientation (edge b→a of the face's a→b). At a vertex with
//                 several outgoing boundary edges the lowest target index is taken first.
//                 A chain that returns to its start is a loop; others (only in meshes with
//                 inconsistent orientation or non-manifold vertices) are open chains.
//                 Lengths are 3D. Loops start at their lowest vertex; listed by that vertex.
// mesh_defects    counts: faces with a repeated index or zero area (|cross| ≤ 1e-12 ·
//                 bbox-diagonal²), duplicate faces (same vertex set), non-manifold edges (> 2
//                 faces), edges used twice in the same direction (inconsistent orientation),
//                 non-manifold vertices (incident faces that form more than one fan),
//                 isolated vertices (in no face), connected components (by shared edges).
// Cost:    O(F log F) (edge table), O(V + F) memory.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/mesh/edge_table.hpp"
#include "scanpath/mesh/vec3.hpp"

#include <cstddef>
#include <vector>

namespace scanpath::mesh {

double triangle_area(V3 a, V3 b, V3 c);
double mesh_area(const MeshData& mesh);

struct BoundingBox {
    V3 lo, hi;
    bool empty = true;
    double diagonal() const { return empty ? 0.0 : norm(hi - lo); }
};
BoundingBox bounding_box(const MeshData& mesh);

struct BoundaryChains {
    std::vector<std::vector<std::uint32_t>> loops; // vertex cycles (first not repeated)
    std::vector<std::vector<std::uint32_t>> open;  // open chains (first to last)
    double loop_length = 0, open_length = 0;
    std::size_t boundary_edges = 0;
};
BoundaryChains boundary_loops(const MeshData& mesh, const EdgeTable& edges);

struct MeshDefects {
    std::size_t degenerate_faces = 0; // repeated index or zero area
    std::size_t repeated_index_faces = 0;
    std::size_t duplicate_faces = 0;
    std::size_t non_manifold_edges = 0;
    std::size_t inconsistent_edges = 0;
    std::size_t non_manifold_vertices = 0;
    std::size_t isolated_vertices = 0;
    std::size_t components = 0;
};
MeshDefects mesh_defects(const MeshData& mesh, const EdgeTable& edges);

} // namespace scanpath::mesh
