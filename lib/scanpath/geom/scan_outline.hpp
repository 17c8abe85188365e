// scan_outline.hpp: where the scan itself says the object is not — the outline and the
// occlusions of a scan without a base plate (SPEC §9, beyond [A]).
//
// [A] trims the mesh at ∞-points, the returns on the plate the object stands on. Optical and
// laser scans have no plate, but their scan lines still say where the object is not:
//   jump   a step i → i+1 of a path whose height jump |Δh| exceeds
//          max(jump_sigmas × precision, jump_slope × l) (l the footprint step) and
//          jump_local × the far side's own rise (the median |Δh| of the three steps past the
//          jump on its lower side): an occlusion or a silhouette — the steepest slope a
//          scanner resolves is about 80° (tan 80° = 5.67); a surface seen at still more
//          grazing angles goes on as steeply past the step, the surface an occluder hides
//          goes on at its own rise;
//   gap    a footprint step l > gap_factor × spacing: no returns in between (a dropout, the
//          background between two parts);
//   end    the first and the last point of a path (a row of a range image ends where the
//          returns end).
// A run of points between two such cuts (or a path end) that holds a single point — a mixed
// pixel between the two sides of a jump, an isolated return — becomes an ∞-point. Every other
// run gets a virtual ∞-point beyond each of its ends, on the run's own line (extrapolated
// from its end step), at one spacing (a third of the cut's footprint length when that is
// shorter), at the height of the run's end point — unless a return of another path lies
// within half that distance of the place, at a height no jump away (the surface goes on
// there: the path was cut by interleaved returns or by the crossing check). The virtual points are
// [A]'s plate points: path-triangulate tags the edges to them as ∞-edges, trim-boundary removes the
// triangles at them and puts the boundary half-way to them — half a spacing beyond the last return,
// where the silhouette lies on average — and a jump's own triangles never span it.
//
// Input:   pts          points in the scanner frame (u, v, h), acquisition order
//          path_start   first point of each path (ascending, path_start[0] == 0)
//          inf          per point ∞ flag (updated: isolated points become ∞-points)
//          spacing      median footprint step along paths (> 0)
//          precision    height noise (> 0)
// Output:  the virtual points in output order (each before or after a point of pts) and the
//          counts.
// Cost:    O(n log n) (a footprint grid of the points). Determinism: depends only on the input.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace scanpath::geom {

struct OutlineOptions {
    double jump_sigmas = 8;                // a jump is above this many × the precision ...
    double jump_slope = 5.671281819617709; // ... and steeper than this (tan 80°)
    double gap_factor = 4;                 // a footprint step above this × spacing is a gap
    double jump_local = 0; // > 0: a jump also exceeds this × the median |Δh| of the three steps
                           // on its far (lower) side
};

struct VirtualPoint {
    std::uint32_t at = 0; // the point of pts it goes beside
    bool before = false;  // before `at` (a run's start) or after it (a run's end)
    std::array<double, 3> p{0, 0, 0};
};

struct OutlineMarks {
    std::vector<VirtualPoint> points; // in output order
    std::uint64_t jumps = 0, gaps = 0, ends = 0, isolated = 0;
    std::uint64_t covered = 0; // virtual points left out: a return of another path is there
};

OutlineMarks mark_outline(const std::vector<std::array<double, 3>>& pts,
                          const std::vector<std::uint32_t>& path_start,
                          std::vector<std::uint8_t>& inf, double spacing, double precision,
                          const OutlineOptions& opt = {});

// Whether the step a → b is a jump or a gap by these rules.
bool is_outline_cut(const std::array<double, 3>& a, const std::array<double, 3>& b, double spacing,
                    double precision, const OutlineOptions& opt, bool* jump = nullptr);

} // namespace scanpath::geom
