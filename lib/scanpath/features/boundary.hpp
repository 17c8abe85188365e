// boundary.hpp: trimming a triangulation to the object and extracting its boundary ([A] §7,
// SPEC §7).
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <cstdint>
#include <vector>

namespace scanpath::features {

// Why a face is removed (bit flags).
enum TrimReason : std::uint8_t { kKeep = 0, kInfPoint = 1, kInfEdge = 2, kLongEdge = 4 };

// Per face: 0 to keep, else the TrimReason bits.
//   use_inf       remove faces with an ∞-point or an ∞-edge (EdgeKind::Inf in m.edges)
//   max_edge_len  > 0: remove faces with an edge longer than this (x–y length, input units)
// Cost: O(F + E log E).
std::vector<std::uint8_t> classify_faces(const MeshData& m, bool use_inf, double max_edge_len);

// The mesh of the kept faces (keep[f] == 0): vertices no kept face uses are dropped (the
// others keep their order), tagged edges that are no longer edges of a kept face are dropped,
// and edges on the boundary of the kept faces are tagged EdgeKind::Boundary (feature edges
// stay feature edges). Faces and edges stay canonical (sorted).
MeshData keep_faces(const MeshData& m, const std::vector<std::uint8_t>& keep);

// Closed boundary loops of a triangle mesh: each loop lists its vertices in order, the faces
// on the left (outer boundaries ccw, holes cw seen from +z), without repeating the first. At a
// vertex where the boundary touches itself the loop turns by rotating through the faces around
// it, so every boundary half-edge is in exactly one loop. Loops start at their smallest
// half-edge (source, target) and are listed in that order.
// Cost: O(F log F).
std::vector<std::vector<std::uint32_t>> boundary_loops(const MeshData& m);

} // namespace scanpath::features
