// project.hpp: the 3D distance of a point to a surface — Newton projection onto S(u, v).
//
// Input:   s   a surface over [0, 1]²
//          p   the point
//          u0, v0  the start (for a height field: the affine parameters of p's x, y)
// Output:  the foot S(u*, v*) closest to p near the start, (u*, v*) ∈ [0, 1]², and the
//          signed distance (p − S)·n̂, n̂ the unit normal Su × Sv turned to +z (positive:
//          the point lies above the surface). At a clamped boundary foot the distance is
//          |p − S| with the same sign rule.
// Method:  Newton on ∇½|S − p|² with the full Hessian when it is positive definite and
//          the step decreases the distance, else a Gauss–Newton step; steps are clipped to
//          the domain and halved until the distance does not grow. At most 30 iterations
//          (then the best iterate is returned, converged = false).
// Determinism: depends only on the inputs.
// Ref:     The NURBS Book §6.1 (point inversion).
#pragma once

#include "scanpath/fit/bspline.hpp"

namespace scanpath::fit {

struct Projection {
    double u = 0, v = 0;
    Vec3 foot;
    double distance = 0; // signed
    int iterations = 0;
    bool converged = false;
};

Projection project_point(const Surface& s, Vec3 p, double u0, double v0);

// The parameters (u, v) ∈ [0, 1]² where S's x–y equals (x, y): Newton on S_xy(u, v) − (x, y)
// from (u0, v0), clamped to the domain, at most 30 iterations. For a non-rational height field
// (control x, y at the Greville abscissae) S_xy is affine and (u0, v0) from the Domain is
// already exact; with weights ≠ 1 the x–y map bends and this finds the point's own parameters.
std::array<double, 2> invert_xy(const Surface& s, double x, double y, double u0, double v0);

} // namespace scanpath::fit
