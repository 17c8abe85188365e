// reduce_delaunay.hpp: the projected Delaunay neighbourhood graph of a point set, for the
// whole-set reduction schemes 2DTDS and DTPSS (SPEC §2, [W]).
//
// Input:   pts    points in input units (only x, y, z are read; flags are ignored)
// Output:  DelaunayGraph — per point its representative (points with identical x-y form one
//          vertex: the first in input order), local x-y (translated to the first point, so
//          UTM-like offsets keep full precision), z (the group's mean z), and for every
//          representative its Delaunay neighbours in counter-clockwise order (CSR arrays):
//          interior vertices have a closed ring (triangles = consecutive pairs, wrapping),
//          convex-hull vertices an open fan from one hull neighbour to the other (triangles =
//          consecutive pairs, no wrap).
// Method:  tri::PathTriangulator on one-point paths (no path edges are forced: the plain
//          Delaunay triangulation with exact predicates; co-circular ties resolved by its
//          deterministic insertion order).
// Degenerate: all points collinear (or fewer than 3 distinct) → degenerate = true, no rings.
// Cost:    O(n log n) expected time; about 200 bytes per point while building.
// Determinism: depends only on the points and their order.
#pragma once

#include "scanpath/core/types.hpp"

#include <cstdint>
#include <vector>

namespace scanpath::geom {

struct DelaunayGraph {
    std::vector<std::uint32_t> rep;        // per point: its vertex (the group's first point)
    std::vector<std::uint32_t> group_size; // per representative: points in its group (else 0)
    std::vector<double> x, y, z;           // per point: local x-y, z (group mean for reps)
    double x0 = 0, y0 = 0;                 // local frame origin (original = local + origin)
    std::vector<std::uint32_t> ring_start; // size n + 1; ring of rep v: [ring_start[v], [v+1])
    std::vector<std::uint32_t> ring;       // neighbour ids (representatives), ccw
    std::vector<std::uint8_t> hull;        // per point: rep on the convex hull (open fan)
    bool degenerate = false;

    std::size_t size() const { return rep.size(); }
    std::size_t degree(std::uint32_t v) const { return ring_start[v + 1] - ring_start[v]; }
    const std::uint32_t* neighbours(std::uint32_t v) const { return ring.data() + ring_start[v]; }
};

DelaunayGraph delaunay_graph(const std::vector<PathPoint>& pts);

} // namespace scanpath::geom
