// segment_topology.hpp: index-based adjacency of a triangle soup for mesh-segment — edges,
// face→edge, edge→faces and vertex→faces — that tolerates what OpenMesh cannot hold: boundary
// holes, several components, non-manifold edges (> 2 faces) and non-manifold vertices.
//
// Input:   mesh  triangles with indices < vertices.size() (read_ply/read_segment_mesh check it)
// Output:  unique undirected edges (a < b) sorted by (a, b); face_edges[f][k] is the edge
//          (f[k], f[(k+1)%3]); CSR lists edge→faces and vertex→faces in ascending face order.
//          Faces with a repeated vertex index are marked face_ok = 0 and left out of every list.
// Cost:    O(V + F) time, ~60 bytes per face
// Determinism: depends only on the face and vertex order
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace scanpath::mesh {

struct SegmentTopology {
    std::uint32_t n_vertices = 0, n_faces = 0;
    std::vector<std::uint8_t> face_ok;               // 0: degenerate (repeated index)
    std::vector<std::array<std::uint32_t, 2>> edges; // a < b
    std::vector<std::array<std::uint32_t, 3>> face_edges;
    std::vector<std::uint32_t> edge_face_start, edge_face;     // CSR, edges.size() + 1
    std::vector<std::uint32_t> vertex_face_start, vertex_face; // CSR, n_vertices + 1
    std::uint64_t degenerate_faces = 0, boundary_edges = 0, nonmanifold_edges = 0;

    std::size_t n_edges() const { return edges.size(); }
    // Faces on edge e: [edge_face[edge_face_start[e]], ... edge_face_start[e+1])
    const std::uint32_t* edge_faces_begin(std::size_t e) const {
        return edge_face.data() + edge_face_start[e];
    }
    const std::uint32_t* edge_faces_end(std::size_t e) const {
        return edge_face.data() + edge_face_start[e + 1];
    }
    const std::uint32_t* vertex_faces_begin(std::size_t v) const {
        return vertex_face.data() + vertex_face_start[v];
    }
    const std::uint32_t* vertex_faces_end(std::size_t v) const {
        return vertex_face.data() + vertex_face_start[v + 1];
    }
};

SegmentTopology build_segment_topology(const MeshData& mesh);

// Connected components of the faces (sharing an edge), ids 0.. in order of the lowest face;
// degenerate faces get id UINT32_MAX. Returns the number of components.
std::uint32_t face_components(const SegmentTopology& topo, std::vector<std::uint32_t>& comp);

} // namespace scanpath::mesh
