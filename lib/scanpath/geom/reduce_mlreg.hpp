// reduce_mlreg.hpp: MLREG point selection — multiple linear regression on a quadtree
// (SPEC §2, [W] "Generalizing 3D Point Cloud Schemes").
//
// The x-y bounding square of the points is quartered recursively. For a square's point set the
// plane z = a + b1 x + b2 y is fitted by least squares and R^2 = 1 - SSE/SST computed; R := 1
// when SST is 0 or s_z = sqrt(SST/(n-1)) <= noise_floor. A square is quartered while
// 1 - R > gamma and it holds more than 3 points; otherwise its centre of gravity (means of x, y,
// z and of the extra columns) is a selected point. Empty squares select nothing.
//
// Input:   pts          points (x, y, z read), input units; order is irrelevant to the result
//                       except for ties, which do not occur (cells are disjoint)
//          extra        row-major extra columns, pts.size() * n_extra values (may be empty)
//          gamma        correlation tolerance, >= 0
//          noise_floor  input units, >= 0
// Output:  the selected points in quadtree order (children SW, SE, NW, NE, depth first), with
//          the number of points each represents and the largest vertical residual of those
//          points from the square's plane.
// Pre:     finite coordinates
// Cost:    O(n * depth) time, O(n) extra memory. Depth is capped at 48 (a square of side
//          2^-48 of the bounding square); points that coincide in x-y never split further.
// Determinism: depends only on the points and the parameters (fixed child order, two-pass sums).
// Ref:     [W]; plane fit by the centred normal equations (2x2, pseudo-inverse when the points
//          are collinear in x-y).
#pragma once

#include "scanpath/core/types.hpp"

#include <cstddef>
#include <vector>

namespace scanpath::geom {

struct MlregCell {
    PathPoint centroid;        // x, y, z means; flags cleared
    std::vector<double> extra; // means of the extra columns
    std::size_t count = 0;     // input points in the square
    double max_residual = 0;   // max |z - plane| of those points (0 for < 3 points)
    double sum_residual = 0;   // sum of |z - plane|
    int depth = 0;
};

struct MlregStats {
    std::size_t squares = 0; // squares fitted
    int max_depth = 0;
};

std::vector<MlregCell> reduce_mlreg(const std::vector<PathPoint>& pts,
                                    const std::vector<double>& extra, std::size_t n_extra,
                                    double gamma, double noise_floor, MlregStats* stats = nullptr);

// Plane fit of pts[idx[k]]: returns R (>= 0, 1 when SST is 0 or s_z <= noise_floor) and fills
// the plane z = c + bx (x - mx) + by (y - my). Exposed for the tests.
struct PlaneFit {
    double mx = 0, my = 0, mz = 0, bx = 0, by = 0;
    double sse = 0, sst = 0, r = 1;
};
PlaneFit fit_plane(const std::vector<PathPoint>& pts, const std::size_t* idx, std::size_t n,
                   double noise_floor);

} // namespace scanpath::geom
