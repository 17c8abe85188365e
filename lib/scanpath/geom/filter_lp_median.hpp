// filter_lp_median.hpp: the adaptive convex combination of a weighted low-pass and a weighted
// median for the z coordinate of a scan path (SPEC §3, [A] §3), and the plain low-pass.
//
//   z'_i = ζ_i · lp_i + (1 − ζ_i) · med_i,   ζ_i = ϕ_Δz(|lp_i − med_i|)
//   ϕ_Δz(r) = 1 (r ≤ a φ_z), 1 − (r − a φ_z)/((b − a) φ_z) (a φ_z < r < b φ_z), 0 (r ≥ b φ_z)
//   with a = 0.1, b = 1 by default.
//
// The profile is a rectangular signal over the projected arc length w: sample j covers
// [(w_{j−1} + w_j)/2, (w_j + w_{j+1})/2] (width ω_j = (|p_{j−1}p_j| + |p_j p_{j+1}|)/2; the end
// samples of the run half a step). The window of p_i is [w_i − h, w_i + h], h = window/2 (3φ by
// default), shrunk symmetrically where the run ends nearer (so a slope is not biased near its
// ends). A sample's weight is the length of its rectangle inside the window; lp is the weighted
// mean, med the weighted median (the z below which half the window's measure lies; the mean
// of the two middle values when the half falls exactly between two samples).
// A large |lp − med| means a slope or a step (keep the median), a small one noise (keep lp).
// Plain low-pass (--plain): z'_i = lp_i.
// Limit (beyond [A]): with max_shift > 0, z'_i is clamped to [z_i − max_shift, z_i + max_shift].
// Only z changes. The run's end points keep their z (their window is empty).
#pragma once

#include "scanpath/core/types.hpp"

#include <utility>
#include <vector>

namespace scanpath::geom {

struct LpMedianParams {
    double half_window = 0; // h, input units (1.5 φ by default)
    double phi_z = 0;       // mean |Δz| of the raw data, input units
    double zeta_low = 0.1;  // a: pure low-pass for |lp − med| ≤ a φ_z
    double zeta_high = 1.0; // b: pure median for |lp − med| ≥ b φ_z
    bool plain = false;     // plain low-pass instead
    double max_shift = 0;   // > 0: the result moves z by at most this (clamped); 0 = no limit
    // Slope-adaptive window (beyond [A]; off when min_fraction >= 1 or xy_over_z <= 0): the
    // z noise a point shows is σ_z √(1 + s² (σ_xy/σ_z)²) at profile slope s (x–y noise times
    // the slope), so p_i's half window is half_window · clamp(min_fraction · √(1 + s_i² r²),
    // min_fraction, 1), r = xy_over_z, s_i the raw slope between p_{i−1} and p_{i+1}: small on
    // gentle parts (creases stay sharp), the full window on steep walls.
    double min_fraction = 1;
    double xy_over_z = 0;
};

// ϕ_Δz of SPEC §3 with breakpoints lo = a φ_z, hi = b φ_z.
double phi_dz(double r, double lo, double hi);

// Weighted median of (value, weight) pairs (weights ≥ 0, total > 0); reorders `v`.
double weighted_median(std::vector<std::pair<double, double>>& v);

struct LpMedianScratch {
    std::vector<double> w;
    std::vector<std::pair<double, double>> win;
};

// filter_lp_median_z: one pass over the run in[begin, end).
//
// Output:  out[i].z for begin < i < end − 1 (Jacobi: from `in` only); out has in.size()
//          elements; nothing else is written.
// Cost:    O(Σ k_i log k_i), k_i the number of samples in p_i's window (≈ 3 for uniform
//          sampling at φ); memory O(end − begin) in `scratch`.
// Determinism: depends only on the input values and order.
void filter_lp_median_z(const std::vector<PathPoint>& in, std::size_t begin, std::size_t end,
                        const LpMedianParams& params, std::vector<PathPoint>& out,
                        LpMedianScratch& scratch);

} // namespace scanpath::geom
