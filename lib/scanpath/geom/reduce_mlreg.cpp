#include "scanpath/geom/reduce_mlreg.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::geom {

PlaneFit fit_plane(const std::vector<PathPoint>& pts, const std::size_t* idx, std::size_t n,
                   double noise_floor) {
    PlaneFit f;
    if (n == 0)
        return f;
    for (std::size_t k = 0; k < n; ++k) {
        const PathPoint& p = pts[idx[k]];
        f.mx += p.x;
        f.my += p.y;
        f.mz += p.z;
    }
    const double dn = static_cast<double>(n);
    f.mx /= dn;
    f.my /= dn;
    f.mz /= dn;
    double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0, szz = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const PathPoint& p = pts[idx[k]];
        const double x = p.x - f.mx, y = p.y - f.my, z = p.z - f.mz;
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
        sxz += x * z;
        syz += y * z;
        szz += z * z;
    }
    f.sst = szz;
    // Least squares in the centred coordinates; pseudo-inverse of the 2x2 normal matrix.
    const double tr = sxx + syy;
    const double det = sxx * syy - sxy * sxy;
    if (tr > 0 && det > 1e-12 * tr * tr) {
        f.bx = (syy * sxz - sxy * syz) / det;
        f.by = (sxx * syz - sxy * sxz) / det;
    } else if (tr > 0) {
        // x-y collinear: regress along the principal direction (largest eigenvector).
        const double half = 0.5 * (sxx - syy);
        const double lam = 0.5 * tr + std::sqrt(half * half + sxy * sxy);
        double ux = sxy, uy = lam - sxx;
        if (std::fabs(ux) + std::fabs(uy) == 0) {
            ux = lam - syy;
            uy = sxy;
        }
        const double un = std::hypot(ux, uy);
        if (un > 0 && lam > 0) {
            ux /= un;
            uy /= un;
            const double b = (ux * sxz + uy * syz) / lam;
            f.bx = b * ux;
            f.by = b * uy;
        }
    }
    f.sse = std::max(0.0, szz - (f.bx * sxz + f.by * syz));
    if (szz <= 0 || n < 2 || std::sqrt(szz / (dn - 1)) <= noise_floor) {
        f.r = 1;
    } else {
        const double r2 = 1 - f.sse / szz;
        f.r = std::sqrt(std::clamp(r2, 0.0, 1.0));
    }
    return f;
}

std::vector<MlregCell> reduce_mlreg(const std::vector<PathPoint>& pts,
                                    const std::vector<double>& extra, std::size_t n_extra,
                                    double gamma, double noise_floor, MlregStats* stats) {
    std::vector<MlregCell> out;
    if (pts.empty())
        return out;
    constexpr int kMaxDepth = 48;
    double x0 = pts[0].x, x1 = x0, y0 = pts[0].y, y1 = y0;
    for (const auto& p : pts) {
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
    }
    const double side = std::max(x1 - x0, y1 - y0);
    std::vector<std::size_t> idx(pts.size()), tmp(pts.size());
    for (std::size_t i = 0; i < idx.size(); ++i)
        idx[i] = i;

    struct Square {
        std::size_t b, e; // range in idx
        double x0, y0, side;
        int depth;
    };
    std::vector<Square> stack{{0, pts.size(), x0, y0, side, 0}};
    MlregStats st;
    while (!stack.empty()) {
        const Square s = stack.back();
        stack.pop_back();
        const std::size_t n = s.e - s.b;
        if (n == 0)
            continue;
        ++st.squares;
        st.max_depth = std::max(st.max_depth, s.depth);
        const PlaneFit f = fit_plane(pts, idx.data() + s.b, n, noise_floor);
        // All points at one x-y position can never be separated by quartering.
        bool one_spot = true;
        for (std::size_t k = s.b + 1; k < s.e && one_spot; ++k)
            one_spot = pts[idx[k]].x == pts[idx[s.b]].x && pts[idx[k]].y == pts[idx[s.b]].y;
        if (1 - f.r > gamma && n > 3 && s.depth < kMaxDepth && !one_spot && s.side > 0) {
            // Quarter: stable partition into SW, SE, NW, NE; push in reverse so SW pops first.
            const double mx = s.x0 + 0.5 * s.side, my = s.y0 + 0.5 * s.side;
            std::size_t cnt[4] = {0, 0, 0, 0};
            auto quad = [&](std::size_t i) {
                return (pts[i].x >= mx ? 1 : 0) + (pts[i].y >= my ? 2 : 0);
            };
            for (std::size_t k = s.b; k < s.e; ++k)
                ++cnt[quad(idx[k])];
            std::size_t start[4];
            start[0] = s.b;
            for (int q = 1; q < 4; ++q)
                start[q] = start[q - 1] + cnt[q - 1];
            std::size_t pos[4] = {start[0], start[1], start[2], start[3]};
            for (std::size_t k = s.b; k < s.e; ++k)
                tmp[pos[quad(idx[k])]++] = idx[k];
            std::copy(tmp.begin() + static_cast<std::ptrdiff_t>(s.b),
                      tmp.begin() + static_cast<std::ptrdiff_t>(s.e),
                      idx.begin() + static_cast<std::ptrdiff_t>(s.b));
            const double h = 0.5 * s.side;
            for (int q = 3; q >= 0; --q)
                stack.push_back({start[q], start[q] + cnt[q], (q & 1) ? mx : s.x0,
                                 (q & 2) ? my : s.y0, h, s.depth + 1});
            continue;
        }
        MlregCell c;
        c.count = n;
        c.depth = s.depth;
        c.centroid.x = f.mx;
        c.centroid.y = f.my;
        c.centroid.z = f.mz;
        c.extra.assign(n_extra, 0.0);
        for (std::size_t k = s.b; k < s.e; ++k) {
            const PathPoint& p = pts[idx[k]];
            const double res = std::fabs(p.z - (f.mz + f.bx * (p.x - f.mx) + f.by * (p.y - f.my)));
            c.max_residual = std::max(c.max_residual, res);
            c.sum_residual += res;
            for (std::size_t e = 0; e < n_extra; ++e)
                c.extra[e] += extra[idx[k] * n_extra + e];
        }
        for (std::size_t e = 0; e < n_extra; ++e)
            c.extra[e] /= static_cast<double>(n);
        out.push_back(std::move(c));
    }
    if (stats)
        *stats = st;
    return out;
}

} // namespace scanpath::geom
