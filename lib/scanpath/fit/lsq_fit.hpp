// lsq_fit.hpp: the linear least-squares part of the surface fit (SPEC §10) — the heights z_ij
// of the control points of a height-field NURBS surface, with weights and knots fixed.
//
// Model:   P_ij = (x(ξᵢ), y(ηⱼ), z_ij), ξ, η the Greville abscissae of the knots, x, y the
//          affine map of the footprint (Domain). Each point k has parameters (u_k, v_k) and
//          height z_k; the rows R_ij(u_k, v_k) (rational basis) give the residual
//          z_k − Σ R_ij z_ij.
// Solves:  min Σ_k (z_k − S_z(u_k, v_k))² + λ E(z), E the discrete smoothing energy of the
//          control net: thin-plate (second differences along i, along j, and √2 × the mixed
//          difference) plus 1 % of the membrane (first differences). E vanishes only on
//          constant nets (membrane), so with λ > 0 and at least one point the normal matrix
//          is positive definite: knot spans without points (the corners of a round part,
//          holes, dropouts) take the smoothest continuation instead of making the system
//          singular. λ = smooth × trace(AᵀA) / trace(DᵀD), so `smooth` is relative to the data
//          and independent of units and point count.
// Solver:  sparse normal equations (bandwidth (p+1)(q+1) neighbours per unknown), Eigen's
//          SimplicialLDLT with its AMD ordering: deterministic, single-threaded.
// Ref:     P. Eilers, B. Marx, Flexible smoothing with B-splines and penalties, Stat. Sci. 11
//          (1996) (difference penalties on the coefficients).
#pragma once

#include "scanpath/fit/bspline.hpp"

#include <cstddef>
#include <vector>

namespace scanpath::fit {

// u = (x − x0) / sx, v = (y − y0) / sy.
struct Domain {
    double x0 = 0, y0 = 0, sx = 1, sy = 1;
    double u(double x) const { return (x - x0) / sx; }
    double v(double y) const { return (y - y0) / sy; }
    double x(double u) const { return x0 + sx * u; }
    double y(double v) const { return y0 + sy * v; }
};

// Greville abscissa of control point i: the mean of knots i + 1 … i + p.
double greville(const std::vector<double>& knots, int p, int i);

// A surface frame without heights: degrees, knots, weights (all 1 when w is empty), control x, y
// at the Greville abscissae, z = 0. Pre: valid knots.
Surface make_frame(int p, int q, std::vector<double> U, std::vector<double> V,
                   std::vector<double> w, const Domain& dom);

struct LsqStats {
    double lambda = 0; // the absolute smoothing weight used
    double condition = 0; // max / min of the LDLᵀ diagonal: a cheap estimate of cond(AᵀA + λDᵀD)
    std::size_t empty_controls = 0; // control points whose basis function no point touches
};

// Sets s.ctrl[*].z to the least-squares heights. uv[k] = (u_k, v_k) in [0, 1]², z[k] the
// heights, row_weight[k] > 0 the weight of point k's squared residual (empty: all 1).
// smooth ≥ 0 is the relative weight of E (0: none; then a rank-deficient system throws
// InputError naming the cause). Throws InputError when the solve fails.
// Cost: O(N (p+1)²(q+1)²) to accumulate, a sparse LDLᵀ of n·m unknowns to solve.
void fit_heights(Surface& s, const std::vector<std::array<double, 2>>& uv,
                 const std::vector<double>& z, double smooth, const std::vector<double>& row_weight,
                 LsqStats* stats = nullptr);

} // namespace scanpath::fit
