// reduce_scanline.hpp: point selection along one scan line (SPEC §2, [W] "Generalizing Scan
// Line Schemes", [A] §2.2): TDS, ATDSO, ATDSZ, ULREG, and the deviation measures used to audit
// them.
//
// Every function reduces the run pts[begin, end) of one path and APPENDS the indices it keeps
// (absolute indices into pts, ascending) to `keep`. The run's first and last point are always
// kept (a run of one point keeps it once). Nothing outside [begin, end) is read.
//
// Input:   pts    the path's points, input units (only x, y, z are read)
//          eps    tolerance, input units, >= 0
// Cost:    TDS and ULREG O(k) time, O(1) space per run of k points. ATDSO/ATDSZ: the paper's
//          algorithm is O(k^2) per run; reduce_atdso/reduce_atdsz give the same output with
//          kinetic bounds (see below), typically O(k log k); the *_reference functions are the
//          literal O(k^2) algorithm, kept for the tests that prove the outputs identical.
// Determinism: depends only on the input and the parameters.
//
// Distances (the same functions are used by the algorithms and by the audit):
//   line_distance(q, a, b)     3D distance of q from the infinite line a-b (|q-a| if a == b)
//   segment_distance(q, a, b)  3D distance of q from the segment [a, b]
//   vertical_deviation(q,a,b)  |z_q - z_chord| where z_chord is the chord's height at q's
//                              projected position along it, clamped to the chord's ends; for a
//                              chord with no x-y extent, the distance of z_q from [z_a, z_b]
//
// Choices where SPEC/[W] leave room (stated in tds-reduce --help and docs/reduction.md):
//   TDS   the axis goes through p_0 and the next point that differs from p_0 (a repeated point
//         gives no direction); distance to the infinite axis line, as in [W].
//   ATDSO distance to the chord SEGMENT [p_0, p_i] rather than its infinite line: identical when
//         the foot of the perpendicular falls on the chord (every path that advances), and it
//         makes "every removed point lies within eps of the chord that replaced it" hold on any
//         path, also one that folds back.
//   ATDSZ vertical distance at the clamped projected position (same reason).
//   ULREG z is regressed on w, the projected arc length from the run start; r := 1 when s_w or
//         s_z is 0 or s_z <= noise_floor; when 1 - |r| > gamma the last point read is kept and
//         starts the next run ([W]: "the first and the last point read are defined to be
//         relevant ... restarted with the last point read").
#pragma once

#include "scanpath/core/types.hpp"

#include <cstddef>
#include <string_view>
#include <vector>

namespace scanpath::geom {

double line_distance(const PathPoint& q, const PathPoint& a, const PathPoint& b);
double segment_distance(const PathPoint& q, const PathPoint& a, const PathPoint& b);
double vertical_deviation(const PathPoint& q, const PathPoint& a, const PathPoint& b);

// How far from the chord that replaces them the points a length-tolerance reduction removed
// may lie, for the header's reduction_method and epsilon: 2ε for tds and tds-inf (within ε of
// the axis through the run's first two points, and so is the run's last point: SPEC §2), ε for
// the others; 0 without a tolerance.
double chord_tolerance(std::string_view method, double eps);

// TDS: axis through p_0 and p_1; walk while points lie within eps (line_distance) of the
// axis; the last point inside is kept and becomes the new p_0.
// Bound: every removed point is within eps of its run's axis.
void reduce_tds(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end, double eps,
                std::vector<std::size_t>& keep);

// ATDSO: p_0 fixed, axis p_0 -> p_i (last point read); p_{i-1} is redundant while every
// p_j, 0 < j < i, is within eps (segment_distance) of the axis; otherwise keep p_{i-1} and
// restart from it. Bound: every removed point is within eps of the chord between its kept
// neighbours.
void reduce_atdso(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end, double eps,
                  std::vector<std::size_t>& keep);
void reduce_atdso_reference(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end,
                            double eps, std::vector<std::size_t>& keep);

// ATDSZ: ATDSO with vertical_deviation. Bound: removed points within eps vertically.
void reduce_atdsz(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end, double eps,
                  std::vector<std::size_t>& keep);
void reduce_atdsz_reference(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end,
                            double eps, std::vector<std::size_t>& keep);

// ULREG: running univariate regression of z on w (Welford updates, O(1) per point).
//   gamma        correlation tolerance, >= 0: the run stops when 1 - |r| > gamma
//   noise_floor  s_z at or below it counts as r = 1 (input units, >= 0)
void reduce_ulreg(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end,
                  double gamma, double noise_floor, std::vector<std::size_t>& keep);

// Kinetic-bound statistics of the last reduce_atdso/reduce_atdsz calls on this thread (for the
// report and the tests): direct distance evaluations versus the k(k-1)/2-type count the literal
// algorithm performs.
struct AtdsCounters {
    unsigned long long direct = 0;    // distance evaluations done
    unsigned long long reference = 0; // evaluations the O(k^2) algorithm would have done
};
AtdsCounters& atds_counters();

} // namespace scanpath::geom
