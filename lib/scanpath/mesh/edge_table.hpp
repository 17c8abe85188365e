// edge_table.hpp: the undirected edges of a triangle mesh with their incident faces.
//
// Input:   mesh faces (indices in range). Faces with a repeated vertex index are skipped
//          (they have no proper edges; mesh_metrics counts them as degenerate).
// Output:  edges sorted by (a, b), a < b; for each edge the number of incident faces, the
//          first two incident faces (ascending face index; kNoFace when absent), and how
//          many faces traverse it a→b and b→a (orientation check).
// Cost:    O(F log F) time, O(F) memory (3 half-edges per face, sorted once).
// Determinism: depends only on the face list.
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace scanpath::mesh {

inline constexpr std::uint32_t kNoFace = 0xffffffffu;

struct EdgeTable {
    std::vector<std::array<std::uint32_t, 2>> edges; // (a, b), a < b, sorted
    std::vector<std::uint32_t> face_count;
    std::vector<std::array<std::uint32_t, 2>> faces; // first two incident faces
    std::vector<std::uint32_t> forward;              // faces traversing a→b
    // Index of edge {a, b} (any order), or edges.size() when absent. O(log E).
    std::size_t find(std::uint32_t a, std::uint32_t b) const;
};

EdgeTable build_edge_table(const MeshData& mesh);

// A face whose three vertex indices are not distinct.
inline bool has_repeated_index(const std::array<std::uint32_t, 3>& f) {
    return f[0] == f[1] || f[1] == f[2] || f[0] == f[2];
}

} // namespace scanpath::mesh
