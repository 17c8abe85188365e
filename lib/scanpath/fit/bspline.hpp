// bspline.hpp: tensor-product B-spline / NURBS surfaces (SPEC §10) — knot vectors, the
// Cox–de Boor basis and its derivatives, evaluation of S(u, v) and its partial derivatives.
//
// S(u, v) = Σᵢ Σⱼ N_{i,p}(u) N_{j,q}(v) w_ij P_ij / Σᵢ Σⱼ N_{i,p}(u) N_{j,q}(v) w_ij with clamped
// knot vectors over [0, 1] (p + 1 equal knots at each end). Control points are stored row-major
// by the u index: ctrl[i * m + j], i < n (u direction), j < m (v direction).
// Ref: L. Piegl, W. Tiller, The NURBS Book, 2nd ed., Springer 1997 (A2.1, A2.3, A4.4).
#pragma once

#include "scanpath/mesh/vec3.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace scanpath::fit {

// Points and vectors: the plain 3-vector of the mesh metrics.
using Vec3 = mesh::V3;
using mesh::cross;
using mesh::dot;

// Clamped knot vector of n control points, degree p, over [0, 1]: p + 1 zeros, the inner
// knots, p + 1 ones (n + p + 1 knots). Uniform inner knots k / (n − p), k = 1 … n − p − 1.
// Pre: n ≥ p + 1, p ≥ 1.
std::vector<double> uniform_knots(int n, int p);

// Whether knots is a valid clamped knot vector for n control points of degree p: size
// n + p + 1, non-decreasing, p + 1 zeros and ones at the ends, inner knots in (0, 1) with no
// knot repeated more than p times.
bool valid_knots(const std::vector<double>& knots, int n, int p);

// Knot span index s with knots[s] ≤ u < knots[s + 1] (u = 1: the last non-empty span).
// Pre: valid clamped knots; u is clamped to [0, 1]. Cost: O(log n).
int find_span(const std::vector<double>& knots, int n, int p, double u);

// The p + 1 non-zero basis functions N_{s−p..s, p}(u) and their first d derivatives (d ≤ 2):
// out[k][r] is the k-th derivative of N_{s−p+r}. Pre: p ≤ kMaxDegree.
inline constexpr int kMaxDegree = 7;
using BasisRow = std::array<double, kMaxDegree + 1>;
void basis_derivs(const std::vector<double>& knots, int p, int span, double u, int d,
                  std::array<BasisRow, 3>& out);

// A tensor-product NURBS surface over [0, 1]².
struct Surface {
    int p = 3, q = 3; // degrees in u and v
    int n = 0, m = 0; // control points in u and v
    std::vector<double> U, V;
    std::vector<Vec3> ctrl; // n * m, ctrl[i * m + j]
    std::vector<double> w;  // n * m weights (> 0); all 1 for a non-rational B-spline
    bool rational() const;  // some weight differs from the first
};

// S and its partial derivatives at (u, v).
struct SurfacePoint {
    Vec3 s, su, sv, suu, suv, svv;
};

// S(u, v). Cost: O((p + 1)(q + 1)).
Vec3 evaluate(const Surface& s, double u, double v);

// S and its first and second partial derivatives at (u, v) (rational quotient rule).
SurfacePoint evaluate_derivs(const Surface& s, double u, double v);

} // namespace scanpath::fit
