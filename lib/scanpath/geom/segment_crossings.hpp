// segment_crossings.hpp: all intersecting pairs among projected segments, via a uniform grid.
//
// Input:   xy     point coordinates (x, y), any order
//          segs   segments as pairs of point indices (a != b)
//          query  indices into segs to test against all segments; empty = test all pairs
// Output:  calls visit(i, j, kind) once per intersecting pair, i < j when query is empty
//          (i = the query segment otherwise), in ascending (i, j) order (with a query: in
//          query order, then ascending j).
//          kind: Proper (interiors cross at one point), Touch (an endpoint lies on the other
//          segment, or collinear overlap). Pairs sharing an endpoint index are skipped.
// Exactness: decisions use the exact orient2d.
// Cost:    O(n + m + k) expected for roughly uniform data, m = grid cells visited by segments
//          (Σ length / cell size); memory O(n + m). With fewer than one query per 16
//          segments, the grid holds only the queries (each segment is looked up in it).
// Determinism: output order depends only on the input.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace scanpath::geom {

enum class CrossingKind { Proper, Touch };

using Seg = std::array<std::uint32_t, 2>;

void find_segment_crossings(
    const std::vector<std::array<double, 2>>& xy, const std::vector<Seg>& segs,
    const std::vector<std::uint32_t>& query,
    const std::function<void(std::uint32_t, std::uint32_t, CrossingKind)>& visit);

// Classify one pair exactly; returns false when they do not intersect.
bool segments_intersect(const std::array<double, 2>& a, const std::array<double, 2>& b,
                        const std::array<double, 2>& c, const std::array<double, 2>& d,
                        CrossingKind& kind);

} // namespace scanpath::geom
