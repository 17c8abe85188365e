#include "scanpath/fit/project.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::fit {

namespace {

constexpr int kMaxIterations = 30;

struct Step {
    double du = 0, dv = 0;
};

// Newton step when the Hessian is positive definite, else Gauss–Newton (second-order terms
// dropped); zero when both systems are singular.
Step newton_step(const SurfacePoint& sp, Vec3 r, bool full) {
    const double g0 = dot(sp.su, r), g1 = dot(sp.sv, r);
    double h00 = dot(sp.su, sp.su), h01 = dot(sp.su, sp.sv), h11 = dot(sp.sv, sp.sv);
    if (full) {
        h00 += dot(sp.suu, r);
        h01 += dot(sp.suv, r);
        h11 += dot(sp.svv, r);
    }
    const double det = h00 * h11 - h01 * h01;
    if (!(h00 > 0 && det > 1e-300))
        return full ? newton_step(sp, r, false) : Step{};
    return {(-g0 * h11 + g1 * h01) / det, (-g1 * h00 + g0 * h01) / det};
}

double signed_distance(const SurfacePoint& sp, Vec3 p) {
    Vec3 nrm = cross(sp.su, sp.sv);
    if (nrm.z < 0)
        nrm = -1.0 * nrm;
    const Vec3 r = p - sp.s;
    const double len = std::sqrt(dot(r, r));
    const double nl = std::sqrt(dot(nrm, nrm));
    const double side = nl > 0 ? dot(r, nrm) : r.z;
    return side < 0 ? -len : len;
}

} // namespace

Projection project_point(const Surface& s, Vec3 p, double u0, double v0) {
    Projection best;
    best.u = std::clamp(u0, 0.0, 1.0);
    best.v = std::clamp(v0, 0.0, 1.0);
    SurfacePoint sp = evaluate_derivs(s, best.u, best.v);
    double f = dot(sp.s - p, sp.s - p);
    bool full = true;
    for (int it = 0; it < kMaxIterations; ++it) {
        best.iterations = it + 1;
        const Step st = newton_step(sp, sp.s - p, full);
        double t = 1.0;
        bool improved = false;
        for (int halve = 0; halve < 20 && !improved; ++halve, t *= 0.5) {
            const double u = std::clamp(best.u + t * st.du, 0.0, 1.0);
            const double v = std::clamp(best.v + t * st.dv, 0.0, 1.0);
            const SurfacePoint cand = evaluate_derivs(s, u, v);
            const double fc = dot(cand.s - p, cand.s - p);
            if (fc <= f) {
                const double moved = std::abs(u - best.u) + std::abs(v - best.v);
                best.u = u;
                best.v = v;
                sp = cand;
                const bool tiny = moved < 1e-14 || f - fc <= 1e-30 * (1 + f);
                f = fc;
                improved = true;
                if (tiny) {
                    best.converged = true;
                }
            }
        }
        if (!improved) {
            if (full) { // the full Newton direction did not help: try Gauss–Newton once
                full = false;
                continue;
            }
            best.converged = true;
        }
        if (best.converged)
            break;
        full = true;
    }
    best.foot = sp.s;
    best.distance = signed_distance(sp, p);
    return best;
}

std::array<double, 2> invert_xy(const Surface& s, double x, double y, double u0, double v0) {
    double u = std::clamp(u0, 0.0, 1.0), v = std::clamp(v0, 0.0, 1.0);
    for (int it = 0; it < kMaxIterations; ++it) {
        const SurfacePoint d = evaluate_derivs(s, u, v);
        const double fx = d.s.x - x, fy = d.s.y - y;
        const double det = d.su.x * d.sv.y - d.sv.x * d.su.y;
        if (!(std::abs(det) > 1e-300))
            break;
        const double du = (-fx * d.sv.y + fy * d.sv.x) / det;
        const double dv = (-fy * d.su.x + fx * d.su.y) / det;
        const double nu = std::clamp(u + du, 0.0, 1.0), nv = std::clamp(v + dv, 0.0, 1.0);
        const bool tiny = std::abs(nu - u) + std::abs(nv - v) < 1e-15;
        u = nu;
        v = nv;
        if (tiny)
            break;
    }
    return {u, v};
}

} // namespace scanpath::fit
