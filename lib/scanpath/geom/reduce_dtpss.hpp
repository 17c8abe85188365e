// reduce_dtpss.hpp: DTPSS point selection — remove the flattest interior vertex of a
// triangulation while its total absolute curvature is below ε (SPEC §2 and §5.4, [W]).
//
// Method:  the projected Delaunay triangulation of the points (reduce_delaunay.hpp). Every
//          removable vertex (interior: not on the convex hull; not pinned by the caller; not
//          in a group of points with identical x-y) whose TAC(v) < ε waits in a min-heap keyed
//          by (TAC, index). The smallest is removed and its hole re-triangulated by Delaunay
//          ears (a convex ear of the star polygon whose circumcircle holds no other polygon
//          vertex — exact orient2d/incircle), so the triangulation stays the Delaunay
//          triangulation of the remaining points. The TAC of the polygon's vertices is then
//          recomputed (their stars changed; no other star did) and they are re-queued (stale
//          entries are skipped by a per-vertex version). Stops when no vertex qualifies.
//          [W] removes from its TAC-optimised triangulation; this one stays Delaunay, so the
//          result does not depend on an optimiser's flip order.
// TAC(v) = K⁺ + K⁻ = 2K⁺ − K with K = 2π − Σθ_i (star angles) and K⁺ = 2π − the perimeter of
//          the spherical convex hull of the star's edge directions (0 when v is not a vertex
//          of the star's convex hull) — tri/criteria.hpp's definition (tested equal).
//          Radians: ε is an angle, not a length (independent of the units).
// Audit:   for each removed vertex, the vertical distance of its z from the re-triangulated
//          hole at its x-y at the moment of removal (dev_*). This is a measurement, not a
//          bound: TAC < ε bounds how far the star is from flat, not a distance.
// Input:   pts     the whole point set (x, y, z), input units
//          pinned  per point: never removed (may be empty)
//          eps     ≥ 0 (radians)
// Output:  keep flags per point; optional final triangles (point indices of representatives,
//          counter-clockwise, smallest first, sorted).
// Cost:    O(n log n) for bounded degrees: each removal O(d³) for the ears (d = degree, ~6)
//          plus O(d) TAC updates of O(d'²) and heap pushes.
// Determinism: depends only on the points (their order only breaks exact ties).
#pragma once

#include "scanpath/core/types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace scanpath::geom {

struct DtpssStats {
    std::size_t removed = 0;
    std::size_t candidates = 0; // removable vertices (interior, not pinned)
    std::size_t tac_evaluations = 0;
    std::size_t fallback_ears = 0;   // ears taken without the Delaunay test (never expected)
    double max_removed_tac = 0;      // largest TAC of a vertex when it was removed (< eps)
    double max_dev = 0, sum_dev = 0; // vertical distance of removed vertices from their hole
};

std::vector<std::uint8_t> select_dtpss(const std::vector<PathPoint>& pts,
                                       const std::vector<std::uint8_t>& pinned, double eps,
                                       DtpssStats* stats = nullptr,
                                       std::vector<std::array<std::uint32_t, 3>>* faces = nullptr);

// TAC of a vertex at v with the closed counter-clockwise star ring[0..k) (neighbour
// positions), as in tri::vertex_tac. Exposed for the tests.
double star_tac(const std::array<double, 3>& v, const std::array<double, 3>* ring, std::size_t k);

} // namespace scanpath::geom
