// filter_gravitation.hpp: the adaptive limited gravitation filter for the x–y coordinates of a
// scan path (SPEC §3, [A] §3), and the plain Laplacian it is compared with.
//
//   p'_i = ϑ_i · ( m_i + ν_i (p_i − m_i) ) + (1 − ϑ_i) p_i,   m_i = (p_{i−1} + p_{i+1}) / 2
//
// i.e. the neighbours are attracted towards p_i by ν_i before averaging. [A]'s printed formula
// is garbled by the PDF extraction; this is SPEC §3's reading of it.
//   ϑ_i = ϕ_dist(min(|p_{i−1}p_i|, |p_i p_{i+1}|)),
//   ϕ_dist(d) = 1 (d ≤ d_a), (d_b − d)/(d_b − d_a) (d_a < d < d_b), 0 (d ≥ d_b);
//   ν_i = min(1, φ / (|p_{i−1}p_i| + |p_i p_{i+1}|))      (1 when both steps are 0).
// Plain Laplacian (--plain): p'_i = m_i (ϑ = 1, ν = 0).
// Only x and y change; z and the flags are copied. Distances are projected (x–y).
// Shift limit (beyond [A]): with max_shift > 0 a point moves by at most max_shift in x–y (the
// displacement is shortened, its direction kept). A point next to a long step — the end of a
// stretch a reduction thinned out, where ν is small and the neighbours' midpoint lies far
// away — would otherwise jump towards that midpoint and leave the surface the removed points
// were on.
#pragma once

#include "scanpath/core/types.hpp"

#include <vector>

namespace scanpath::geom {

struct GravitationParams {
    double d_a = 0.025; // full adaption below this step, input units (SPEC: 0.025 mm)
    double d_b = 0.075; // no adaption above this step, input units (SPEC: 0.075 mm)
    double phi = 0;     // mean step φ of the raw data, input units (> 0 for attraction)
    bool plain = false; // plain Laplacian instead
    double max_shift = 0; // > 0: x–y displacement at most this, input units (0 = no limit)
};

// ϕ_dist of SPEC §3. d_b ≤ d_a degenerates to a step at d_a.
double phi_dist(double d, double d_a, double d_b);

// filter_gravitation_xy: one pass over the run in[begin, end).
//
// Input:   in     path points; the run [begin, end) is filtered as if it were a whole path
//          params see GravitationParams
// Output:  out[i].x, out[i].y for begin < i < end − 1 (Jacobi: computed from `in` only);
//          out must have in.size() elements; nothing else in `out` is written.
//          The run's first and last points are not moved.
// Cost:    O(end − begin), no allocation.
void filter_gravitation_xy(const std::vector<PathPoint>& in, std::size_t begin, std::size_t end,
                           const GravitationParams& params, std::vector<PathPoint>& out);

} // namespace scanpath::geom
