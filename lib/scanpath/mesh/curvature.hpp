// curvature.hpp: discrete curvature energies of a triangle mesh (SPEC §5.4 and §5 ABN).
//
// star_curvature — one vertex v with ring vertices n_1..n_k (the other corners of v's
// incident faces, each once) and the sum of the face angles at v (angle_sum):
//   K(v)  = 2π − Σ θ_i                                   (angle defect)
//   K⁺(v) = 2π − Σ θ'_j, θ'_j the angles at v of the faces incident to v of the convex hull
//           of v's star; K⁺ = 0 when v is not a vertex of that hull (inside it, or on a face
//           or edge of it)
//   K⁻(v) = K⁺(v) − K(v),   TAC(v) = K⁺(v) + K⁻(v)
// Method:  near v the hull of the star is the cone v + cone{n_i − v}. v is a hull vertex iff
//          some direction a has a·(n_i − v) > 0 for all i (tried: ∓ the area-weighted vertex
//          normal; otherwise the exact minimum-norm point of conv{u_i}, u_i the unit ray
//          directions, over all triples of rays, accepted when its norm is > 1e-9). The
//          hull's faces at v are then the 2D convex hull of the rays projected centrally onto
//          the plane a·x = 1; θ'_j are the 3D angles between consecutive extreme rays.
// Cost:    O(k log k) usually, O(k⁴) when no normal direction separates (saddles: the
//          triple search; k ≤ 40, beyond that K⁺ = 0 is taken and counted).
//
// mesh_tac — the sum over interior vertices: every incident edge has exactly two faces and
//          the incident faces form one fan (a closed disc). Degenerate faces (repeated index)
//          are ignored.
// abn_energy — Σ over interior edges (exactly two incident non-degenerate faces) of the angle
//          between the unit normals of the two faces (Dyn–Levin–Rippa "angle between
//          normals"). Faces of zero area contribute 0. A second sum leaves out edges tagged
//          path, ∞ or feature in mesh.edges (the flippable edges SPEC §5 --criterion abn
//          minimises over).
// Determinism: sums in vertex / edge index order.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/mesh/edge_table.hpp"
#include "scanpath/mesh/vec3.hpp"

#include <cstddef>
#include <vector>

namespace scanpath::mesh {

struct StarCurvature {
    double k = 0, k_plus = 0, k_minus = 0, tac = 0;
    bool hull_vertex = false; // v is a vertex of the hull of its star
    bool gave_up = false;     // no separating direction search (k > 40): K⁺ taken as 0
};

StarCurvature star_curvature(V3 v, const std::vector<V3>& ring, double angle_sum);

// Interior vertex flags (1 = interior) for mesh_tac's definition.
std::vector<unsigned char> interior_vertices(const MeshData& mesh, const EdgeTable& edges);

struct TacResult {
    double total = 0;
    double k_plus = 0, k_minus = 0; // sums of K⁺ and K⁻
    std::size_t interior_vertices = 0;
    std::size_t hull_vertices = 0; // interior vertices with K⁺ > 0 (v is a hull vertex)
    std::size_t gave_up = 0;
};

TacResult mesh_tac(const MeshData& mesh, const EdgeTable& edges);

struct AbnResult {
    double total = 0;    // over all interior edges
    double untagged = 0; // over interior edges not tagged path/∞/feature
    std::size_t interior_edges = 0;
    std::size_t untagged_edges = 0;
};

AbnResult abn_energy(const MeshData& mesh, const EdgeTable& edges);

} // namespace scanpath::mesh
