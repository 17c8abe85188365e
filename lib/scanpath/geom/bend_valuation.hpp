// bend_valuation.hpp: fuzzy sharp-bend valuations along a scan path's profile (SPEC §4 steps
// 1–5, [A] §4): angle, compensation and curvature valuation, their algebraic OR, and the
// neighbourhood reinforcement.
//
// The profile is (w_i, z_i), w the projected arc length. Angles are signed turning angles in
// the (w, z) plane: a clockwise turn (the profile goes over a ridge) is an *upper* bend, an
// anticlockwise one (a valley, the foot of a wall) a *lower* bend.
//
//   F_bigangle(α) = 0 (|α| ≤ 10°), (|α| − 10°)/55° (< 65°), 1;   F_bigcurv(c) likewise 0.1, 1 /mm
//   1. av_i = max(min(0.9, F(α_i)), share of r_2nd): r_2nd = min(0.9, F(γ)), γ the angle between
//      p_{i−1}p_i and p_{i+1}p_{i+2}, shared by p_i, p_{i+1} in proportion to their turning
//      angles of γ's sign (equally when both are 0); r_2nd = 0 when |p_i p_{i+1}| > 0.1 mm.
//   2. Regression lines before / after p_i (p_i in both): a side takes consecutive points while
//      the projected step is ≤ max_gap (φ + σ), the accumulated |Δz| from p_i ≤ max_dz
//      (φ_z + σ_z) and at most 5 points. Our choices where SPEC/[A] are silent: the first
//      neighbour is always taken when its step is ≤ max_gap (a line needs two points; with a
//      side of one point cv = uv = 0); the lines are total-least-squares (orthogonal) fits,
//      which stay well defined on vertical walls where a z-on-w fit is not. δ = signed angle
//      between the lines, cv_i = min(0.8, F(δ)).
//   3. Δw_k, Δz_k: the extent of line k over its points (projections onto the line);
//      [A]: c = (Δz_1/Δw_1 − Δz_2/Δw_2)/L, L = √((Δw_1 + Δw_2)² + (Δz_1 + Δz_2)²), in 1/mm;
//      uv_i = min(0.8, F_bigcurv(c)); c > 0 is an upper bend.
//      Going beyond [A] (CurvatureMode::Angle, the default): the slope difference is replaced
//      by the turning angle between the lines, c = −δ/L (δ in radians). Both agree to first
//      order on gentle profiles (Δ slope ≈ Δ angle), but the slopes blow up on the steep walls
//      a touch probe climbs: there x–y noise of a few µm on x–y steps of a few tens of µm
//      turns tan(84° ± 3°) into 6…19 and [A]'s c saturates uv at every wall point, so a whole
//      wall becomes one bend interval and its foot and top edge merge. CurvatureMode::Slope
//      is [A]'s literal formula.
//   4. v = ⊕(av, cv, uv), ⊕(r, s) = r + s − r s.
//   5. nv_i = ⊕(v_i, ⊕_{j≠i} v_j · 0.63 · exp(−0.231 (s_j − s_i)²)) (s in mm) over the points j
//      of the same kind, cut where the weight drops below 0.01. [A] takes s = w. Going beyond
//      [A] (NbhdDistance::Arc, the default): s is the profile's own arc length
//      Σ √(Δw² + Δz²). On a steep wall (84° in the synthetic objects, a touch probe's
//      climb) w hardly advances — a 15 mm wall is 1.6 mm of w — so with s = w the top edge
//      reinforces every point down to the foot and the wall fills with bend intervals;
//      on gentle profiles the two agree. NbhdDistance::Projected is [A]'s literal choice.
// Kinds: the valuations disagree in sign now and then (noise, an S-bend). We keep two channels:
// the upper valuation of p_i aggregates only its upper-signed valuations, the lower one only
// its lower-signed ones, each reinforced by its own kind. This is SPEC §4 exactly when a point's
// valuations agree in sign; a point's kind is its stronger channel.
// ∞-points are measured points too: they take part in the geometry and the reinforcement (the
// foot of a wall is often sampled exactly on the plate) but are never marked (bend_selection).
#pragma once

#include "scanpath/core/types.hpp"

#include <vector>

namespace scanpath::geom {

enum class CurvatureMode { Angle, Slope };
enum class NbhdDistance { Arc, Projected };

struct BendParams {
    double mm_per_unit = 1.0; // converts input units to mm for the mm constants
    // 1. angle valuation
    double angle_low_deg = 10.0;     // F_bigangle = 0 up to here
    double angle_high_deg = 65.0;    // F_bigangle = 1 from here
    double angle_limit = 0.9;        // cap of r_angle and r_2nd
    double second_max_step_mm = 0.1; // r_2nd = 0 when |p_i p_{i+1}| exceeds this (mm)
    // 2./3. regression lines
    double max_gap = 0;      // φ + σ, input units
    double max_dz = 0;       // φ_z + σ_z, input units
    int max_points = 5;      // per side, p_i included
    double comp_limit = 0.8; // cap of cv
    double curv_low = 0.1;   // F_bigcurv = 0 up to here (1/mm)
    double curv_high = 1.0;  // F_bigcurv = 1 from here (1/mm)
    double curv_limit = 0.8; // cap of uv
    CurvatureMode curvature = CurvatureMode::Angle;
    // 5. neighbourhood reinforcement
    double nbhd_gain = 0.63;
    double nbhd_rate = 0.231;  // 1/mm²
    double nbhd_cutoff = 0.01; // neighbours with a weight below this are ignored
    NbhdDistance nbhd_distance = NbhdDistance::Arc;
    // 6. selection (bend_selection.hpp)
    double threshold = 0.5;    // t: nv ≥ t opens a selection interval
    double xi = 0.9;           // ξ
    double z_rate = 0.693;     // 1/mm²
    int split_gap = 2;         // weak points that split an interval (0 = [A]: never)
    double split_level = 0.25; // own valuation v of a strong point
};

// Fuzzy sets of SPEC §4 (angles in degrees).
double f_bigangle(double alpha_deg, double low_deg = 10.0, double high_deg = 65.0);
double f_bigcurv(double c, double low = 0.1, double high = 1.0);
inline double fuzzy_or(double r, double s) {
    return r + s - r * s;
}

// Per-point valuations of one path. Signed columns: > 0 upper, < 0 lower (0 none).
struct BendValuations {
    std::vector<double> w;             // profile abscissa (input units)
    std::vector<double> av, cv, uv;    // signed (av: the stronger of its upper/lower parts)
    std::vector<double> v_up, v_low;   // step 4, per channel
    std::vector<double> nv_up, nv_low; // step 5, per channel
    // signed nv of the stronger channel (the point's kind and value)
    double nv(std::size_t i) const { return nv_up[i] >= nv_low[i] ? nv_up[i] : -nv_low[i]; }
};

// bend_valuations: steps 1–5 for the points of one path.
//
// Input:   pts (any length; fewer than 3 points give all-zero valuations), params
// Output:  `out` resized to pts.size() and filled
// Cost:    O(n · max_points) + O(Σ_i m_i), m_i the points with v > 0 within the reinforcement
//          cut-off (|Δw| ≤ 4.2 mm by default) of p_i; memory O(n)
// Determinism: depends only on the input values and order.
void bend_valuations(const std::vector<PathPoint>& pts, const BendParams& params,
                     BendValuations& out);

} // namespace scanpath::geom
