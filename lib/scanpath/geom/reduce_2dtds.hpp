// reduce_2dtds.hpp: 2DTDS point selection — slab flood fill over the projected Delaunay
// graph (SPEC §2, [W] "Generalizing 3D Point Cloud Schemes").
//
// Every vertex of the Delaunay graph is Unmarked, Relevant or Redundant.
//   1. Relevant from the start: the border of the whole set (convex-hull vertices), the
//      caller's pinned points (path ends, the surface points next to ∞-runs) and every point
//      of a group with identical x-y (their z differ; none is dropped).
//   2. Seeds: Relevant vertices in (x, y, index) order (a min-heap; a seed returns to the heap
//      while it has Unmarked neighbours). For a seed s with an Unmarked neighbour, the plane S
//      goes through s and the two other corners a, b of one Delaunay triangle at s with at
//      least one Unmarked corner and no Redundant one — the best-shaped such triangle that is
//      not collinear in 3D (largest 4·√3·area / Σ edge², ties: first in ring order). If there
//      is none, s's Unmarked neighbours become Relevant ([W]: "singular points or pairs that
//      cannot be used to define the plane S are defined to be relevant").
//   3. Flood fill (breadth first) from s, a, b through Unmarked vertices whose orthogonal 3D
//      distance to S is ≤ ε: the slab of height 2ε around S.
//   4. A reached vertex is interior when each of its Delaunay neighbours is reached, is a
//      defining corner, or is Relevant and within ε of S; interior vertices become
//      Redundant, the other reached ones (the slab's border: where the slab leaves the
//      surface) and a, b become Relevant. Repeat 2–4 until no seed has Unmarked neighbours
//      (then every vertex is marked: the graph is connected).
// Guarantee (tested): every removed point lies within ε (orthogonal) of its slab's plane,
//      and so does each of its Delaunay neighbours; so does every point in the triangle fan
//      of the removed point (the surface it sat on is inside the slab).
// Input:   pts     the whole point set (x, y, z), input units
//          pinned  per point: never removed (may be empty = none)
//          eps     ≥ 0, input units
// Output:  keep flags per point; optional per-point slab id (kNoSlab if kept) and the planes.
// Degenerate: all points collinear in x-y → everything kept.
// Cost:    O(n log n) (Delaunay graph, seed heap) + O(Σ slab sizes × degree) = O(n · degree).
// Determinism: depends only on the points (their order only breaks exact ties).
#pragma once

#include "scanpath/core/types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace scanpath::geom {

inline constexpr std::uint32_t kNoSlab = 0xffffffffu;

struct SlabPlane {
    std::array<double, 3> origin{}; // a point of the plane (the seed), original coordinates
    std::array<double, 3> normal{}; // unit normal
};

struct Tds2Stats {
    std::size_t slabs = 0;    // flood fills run
    std::size_t singular = 0; // points made relevant without a plane
    std::size_t removed = 0;
    std::size_t pinned = 0;        // relevant from the start (hull, pinned, groups)
    double max_plane_distance = 0; // largest distance of a removed point to its plane
    double sum_plane_distance = 0;
};

std::vector<std::uint8_t> select_2dtds(const std::vector<PathPoint>& pts,
                                       const std::vector<std::uint8_t>& pinned, double eps,
                                       Tds2Stats* stats = nullptr,
                                       std::vector<std::uint32_t>* slab_of = nullptr,
                                       std::vector<SlabPlane>* planes = nullptr);

} // namespace scanpath::geom
