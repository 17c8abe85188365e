// criteria.hpp: data-dependent triangulations of a path triangulation (SPEC §5.4): ABN and TAC
// energies, greedy improving flips, and the evolutionary TAC search of [W].
//
// All operate on a TriangulationWork (local x-y frame plus per-vertex z) and flip only free
// edges (never path or ∞ edges, never hull edges) whose quadrilateral is strictly convex in
// the projection, so the result stays a valid triangulation of the same points with every
// path edge present.
//
// ABN (Dyn–Levin–Rippa): Σ over interior free edges of the angle (radians) between the unit
//   normals of the edge's two triangles.
// TAC: Σ over interior vertices (not on the convex hull) of K⁺(v) + K⁻(v), with
//   K(v) = 2π − Σ θ_i (star angles at v), K⁺(v) = 2π − Σ θ'_j over the faces at v of the
//   convex hull of v's star (0 when v is inside that hull), K⁻ = K⁺ − K.
// Greedy: edges in a FIFO queue (initially all, in half-edge order); an edge is flipped when
//   that lowers the energy of the affected edges / vertices by more than 1e-12 relative;
//   the four surrounding edges are queued again. Terminates (the energy strictly decreases).
// EA [W]: (μ+λ) evolution of triangulations. Mutation: m(g) = max(1, ⌊m0 / (1 + g)⌋) random
//   legal flips (hyperbolic decrease over generations g), followed by a greedy TAC descent
//   around the flipped edges (memetic step); fitness: total TAC; truncation selection of the
//   best μ among parents and offspring (elitist: never worse than the start).
// Determinism: greedy runs depend only on the input; the EA only on the input and the seed
//   (std::mt19937_64, own mapping to [0,1)).
// Cost: ABN O(flips) after an O(n) pass; TAC evaluation O(d³) per vertex of degree d;
//   EA O(generations × (μ+λ) × mutation work) plus copies of the triangulation (μ+λ copies).
#pragma once

#include "scanpath/tri/path_triangulation.hpp"

#include <cstdint>

namespace scanpath::tri {

enum class Criterion { Delaunay, Abn, Tac };

double abn_energy(const TriangulationWork& w);
double tac_energy(const TriangulationWork& w);
// TAC of one vertex (0 for hull vertices).
double vertex_tac(const TriangulationWork& w, std::uint32_t v);

std::uint64_t improve_abn(TriangulationWork& w);
std::uint64_t improve_tac(TriangulationWork& w);

struct EaOptions {
    std::uint64_t seed = 1;
    int generations = 60;
    int parents = 4;        // μ
    int offspring = 8;      // λ
    double mutation = 0.02; // m0 as a fraction of the free interior edges (at least 1 flip)
};

struct EaResult {
    double tac_start = 0, tac_best = 0;
    int generations = 0;
    std::uint64_t flips = 0; // mutation + descent flips over all offspring
};

EaResult optimize_tac_ea(TriangulationWork& w, const EaOptions& opt);

} // namespace scanpath::tri
