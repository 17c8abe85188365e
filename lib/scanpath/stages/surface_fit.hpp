// surface_fit.hpp: the surface-fit stage — a NURBS surface z = S(u, v) for CAD from a
// (reduced) scan (SPEC §10, [W]).
//
// Input:   a path stream or plain x y z points. ∞-points (column inf = 1) are not on the
//          surface: they are left out of the fit (counted in the report) and bound the
//          footprint of --mesh. Columns feature/value (bend-detect) weight the adaptive knots.
// Method:  u, v affine in x, y over the bounding box of the object points; clamped knots,
//          uniform or adaptive (weighted quantiles of the points' parameters); control
//          points at the Greville abscissae with heights from the smoothed least squares
//          (fit/lsq_fit.hpp); optionally `corrections` rounds of orthogonal reweighting
//          (each point's row weighted by n_z², n the surface normal there, so the squares
//          minimised approach the 3D distances); optionally the (μ+λ) evolution strategy on
//          the weights and inner knots (fit/evolution.hpp). Distances are true 3D point–surface
//          distances (Newton projection, fit/project.hpp).
// Output:  IGES 5.3 entity 128 or STEP AP214 (fit/iges.hpp, fit/step.hpp); optional mesh
//          (PLY: the surface on a grid, trimmed to the footprint) and deviations (the input
//          points with their signed distance as column `distance`).
// Errors:  InputError (exit 1) for no object points, points collinear or coincident in x–y,
//          a singular system with --smooth 0; UsageError (exit 2) for impossible options.
// Memory:  whole input.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/core/types.hpp"
#include "scanpath/fit/bspline.hpp"
#include "scanpath/fit/lsq_fit.hpp"
#include "scanpath/io/json.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace scanpath {

struct SurfaceFitOptions {
    int p = 3, q = 3;              // degrees in u (x) and v (y), 1 … 7
    int n = 8, m = 8;              // control points in u and v, ≥ degree + 1
    bool adaptive_knots = false;   // knots at weighted quantiles of the data instead of uniform
    double smooth = 1e-5;          // relative smoothing weight (lsq_fit.hpp), ≥ 0
    int corrections = 0;           // rounds of orthogonal reweighting after the first fit
    int parameter_corrections = 0; // rounds of Hoschek's correction (x, y, z refitted at the
                                   // points' feet), after the ES
    bool evolution = false;        // --optimize es
    int mu = 50, lambda = 200;     // (μ+λ)-ES population sizes ([W]: (50+200))
    int generations = 100;         // ES generation cap
    double time_limit = 30;        // ES wall-clock cap, s (results then depend on speed)
    std::uint64_t seed = 1;        // ES random seed
    unsigned threads = 1;          // ES evaluation threads (the result does not depend on it)
    std::function<void(int, double)> es_progress; // after each ES generation: (g, best Σd²)
};

// The object points of a stream (∞-points left out) and what the stage reports about them.
struct FitPoints {
    std::vector<fit::Vec3> pts;
    std::vector<double> weight; // knot-placement weight per point (1 + feature value)
    std::size_t inf_points = 0; // left out
    std::vector<fit::Vec3> inf; // ∞-points (their x–y bound the mesh footprint)
};

// The points of paths: object points in stream order, ∞-points apart.
FitPoints collect_points(const std::vector<Path>& paths);

// The affine map of the points' x–y bounding box onto [0, 1]². Throws InputError when the
// points are fewer than 3, or collinear or coincident in x–y (no surface over x–y).
fit::Domain fit_domain(const std::vector<fit::Vec3>& pts);

// Clamped knots of n control points of degree p: uniform, or with the inner knots at the
// weighted quantiles k / (n − p) of the parameters t (values in [0, 1]), kept apart by at
// least 0.1 / (n − p) and strictly inside (0, 1).
std::vector<double> place_knots(const std::vector<double>& t, const std::vector<double>& weight,
                                int n, int p, bool adaptive);

// Distance statistics of points to a surface (absolute 3D distances; RMS of the signed).
struct DistanceStats {
    std::size_t count = 0;
    double rms = 0, mean = 0, max = 0, p95 = 0;
    double sum_squares = 0;
    std::size_t not_converged = 0;
};

struct FitOutcome {
    fit::Surface surface;
    fit::Domain domain;
    fit::LsqStats lsq;
    DistanceStats fit_points;     // the points fitted
    std::vector<double> distance; // signed 3D distance of each fitted point
    double seconds_lsq = 0, seconds_es = 0;
    int generations = 0; // ES generations run
    bool es_stopped_by_time = false;
    double es_start_fitness = 0, es_fitness = 0;
};

// The fit: least squares, then the reweighting rounds, the ES and the parameter correction
// as the options say. Throws InputError (no surface over x-y, a singular system).
FitOutcome fit_surface(const FitPoints& points, const SurfaceFitOptions& opt);

// Signed 3D distances of pts to s (Newton projection from the affine parameters), in order;
// stats (optional) gets their statistics.
std::vector<double> point_distances(const fit::Surface& s, const fit::Domain& dom,
                                    const std::vector<fit::Vec3>& pts, DistanceStats* stats);

// The surface evaluated on a grid and trimmed to the footprint of the object points
// (occupied cells of a grid of about √(N/2) cells a side, closed by one cell where no ∞-point
// lies). Vertices carry no flags; faces counter-clockwise from +z.
MeshData surface_mesh(const fit::Surface& s, const fit::Domain& dom, const FitPoints& points,
                      const StreamHeader& header);

// The report object "fit".
io::Json fit_json(const FitOutcome& f, const SurfaceFitOptions& opt, const FitPoints& points);
io::Json distance_json(const DistanceStats& d);

} // namespace scanpath
