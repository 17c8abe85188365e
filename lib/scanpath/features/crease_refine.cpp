#include "scanpath/features/crease_refine.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

namespace scanpath::features {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Moments {
    double sxx = 0, sxy = 0, sx = 0, syy = 0, sy = 0, n = 0, sxz = 0, syz = 0, sz = 0, szz = 0;
    void add(const std::array<double, 3>& p) {
        sxx += p[0] * p[0];
        sxy += p[0] * p[1];
        sx += p[0];
        syy += p[1] * p[1];
        sy += p[1];
        n += 1;
        sxz += p[0] * p[2];
        syz += p[1] * p[2];
        sz += p[2];
        szz += p[2] * p[2];
    }
    Moments minus(const Moments& o) const {
        return {sxx - o.sxx, sxy - o.sxy, sx - o.sx, syy - o.syy, sy - o.sy,
                n - o.n,     sxz - o.sxz, syz - o.syz, sz - o.sz, szz - o.szz};
    }
};

// Least-squares plane of the moments; ok only with enough points spread over 2D.
PlaneFit fit_plane(const Moments& m, int min_side, double min_spread2, double& sse) {
    PlaneFit f;
    if (m.n < min_side)
        return f;
    const double mx = m.sx / m.n, my = m.sy / m.n, mz = m.sz / m.n;
    const double cxx = m.sxx / m.n - mx * mx, cyy = m.syy / m.n - my * my;
    const double cxy = m.sxy / m.n - mx * my;
    const double half = 0.5 * (cxx + cyy);
    const double rad = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
    if (!(half - rad >= min_spread2))
        return f;
    const double cxz = m.sxz / m.n - mx * mz, cyz = m.syz / m.n - my * mz;
    const double czz = m.szz / m.n - mz * mz;
    const double det = cxx * cyy - cxy * cxy;
    if (!(det > 0))
        return f;
    f.a = (cxz * cyy - cyz * cxy) / det;
    f.b = (cyz * cxx - cxz * cxy) / det;
    f.c = mz - f.a * mx - f.b * my;
    f.ok = true;
    sse = std::max(0.0, m.n * (czz - f.a * cxz - f.b * cyz));
    return f;
}

struct Scan {
    std::vector<std::uint32_t> order;
    std::vector<double> s;
    std::vector<Moments> prefix;
};

// Best split for one direction of the normal (angle phi); updates best when better.
void scan_direction(const std::vector<std::array<double, 3>>& pts, double phi,
                    const CreaseRefineOptions& opt, double max_offset, double min_spread2,
                    Scan& w, TwoPlaneFit& best) {
    const std::size_t m = pts.size();
    const double nx = std::cos(phi), ny = std::sin(phi);
    w.s.resize(m);
    for (std::size_t i = 0; i < m; ++i)
        w.s[i] = pts[i][0] * nx + pts[i][1] * ny;
    w.order.resize(m);
    std::iota(w.order.begin(), w.order.end(), 0u);
    std::sort(w.order.begin(), w.order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return std::tie(w.s[a], a) < std::tie(w.s[b], b);
    });
    w.prefix.assign(m + 1, Moments{});
    for (std::size_t k = 0; k < m; ++k) {
        w.prefix[k + 1] = w.prefix[k];
        w.prefix[k + 1].add(pts[w.order[k]]);
    }
    const Moments& total = w.prefix[m];
    const auto ms = static_cast<std::size_t>(std::max(1, opt.min_side));
    for (std::size_t k = ms; k + ms <= m; ++k) {
        const double s0 = w.s[w.order[k - 1]], s1 = w.s[w.order[k]];
        if (!(s1 > s0))
            continue;
        const double off = 0.5 * (s0 + s1);
        if (std::fabs(off) > max_offset)
            continue;
        double e0 = 0, e1 = 0;
        const Moments& A = w.prefix[k];
        const PlaneFit f0 = fit_plane(A, opt.min_side, min_spread2, e0);
        if (!f0.ok || (best.ok && e0 >= best.sse))
            continue;
        const PlaneFit f1 = fit_plane(total.minus(A), opt.min_side, min_spread2, e1);
        if (!f1.ok || (best.ok && e0 + e1 >= best.sse))
            continue;
        best.ok = true;
        best.side[0] = f0;
        best.side[1] = f1;
        best.nx = nx;
        best.ny = ny;
        best.offset = off;
        best.sse = e0 + e1;
        best.count[0] = k;
        best.count[1] = m - k;
    }
}

double dist_xy(const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1]);
}

} // namespace

TwoPlaneFit fit_two_planes(const std::vector<std::array<double, 3>>& pts,
                           const CreaseRefineOptions& opt) {
    TwoPlaneFit best;
    if (pts.size() < 2 * static_cast<std::size_t>(std::max(1, opt.min_side)) ||
        !(opt.radius > 0))
        return best;
    const double max_offset = opt.max_offset > 0 ? opt.max_offset : opt.radius / 2;
    const double spread = opt.min_spread > 0 ? opt.min_spread : opt.radius / 8;
    const double step = std::clamp(opt.angle_step_deg, 0.5, 90.0) * kPi / 180;
    Scan w;
    const int n = static_cast<int>(std::ceil(kPi / step - 1e-9));
    for (int i = 0; i < n; ++i)
        scan_direction(pts, i * step, opt, max_offset, spread * spread, w, best);
    if (!best.ok)
        return best;
    // refine around the best direction
    const double phi0 = std::atan2(best.ny, best.nx);
    for (int j = -3; j <= 3; ++j)
        if (j != 0)
            scan_direction(pts, phi0 + j * step / 4, opt, max_offset, spread * spread, w, best);
    return best;
}

CreaseRefineResult refine_creases(EditableTriangulation& tri, const CreaseRefineOptions& opt) {
    CreaseRefineResult res;
    const std::size_t nv0 = tri.vertex_count();
    res.dir.assign(nv0, {0.0, 0.0});
    if (!(opt.radius > 0))
        return res;
    const double R = opt.radius;
    const double max_offset = opt.max_offset > 0 ? opt.max_offset : R / 2;
    const double max_shift = opt.max_shift > 0 ? opt.max_shift : R / 2;
    const double snap = opt.snap > 0 ? opt.snap : R / 50;
    const double max_dz = opt.max_dz > 0 ? opt.max_dz : R / 2;
    const double cos_bend = std::cos(opt.min_bend_deg * kPi / 180);

    auto surface = [&](std::uint32_t u) {
        return !tri.point(u).inf && tri.vertex_triangle(u) != kNone;
    };
    // Vertices adjacent to u (each once per incident triangle side; duplicates harmless).
    auto for_neighbours = [&](std::uint32_t u, auto&& f) {
        for (std::uint32_t t : tri.star(u)) {
            const auto& tv = tri.tri(t);
            for (int i = 0; i < 3; ++i)
                if (tv[i] != u)
                    f(tv[i]);
        }
    };

    struct Target {
        std::uint32_t src = 0;
        std::uint32_t a = 0, b = 0;  // path edge a < b; a == b: onto vertex a
        double lam = 0;              // position from a to b
        double z = 0;
        std::array<double, 2> dir{0, 0};
        FeatureKind kind = FeatureKind::None;
        double value = 0;
    };
    std::vector<Target> targets;
    std::vector<std::uint32_t> stamp(nv0, 0);
    std::uint32_t gen = 0;
    std::vector<std::uint32_t> queue;
    std::vector<std::array<double, 3>> pts;

    for (std::uint32_t v = 0; v < nv0; ++v) {
        const PathPoint& pv = tri.point(v);
        if (pv.feature == FeatureKind::None || !surface(v))
            continue;
        ++res.features;
        // 1. neighbourhood
        ++gen;
        queue.assign(1, v);
        stamp[v] = gen;
        pts.clear();
        const auto& xv = tri.xy(v);
        for (std::size_t q = 0; q < queue.size(); ++q) {
            const std::uint32_t u = queue[q];
            const auto& xu = tri.xy(u);
            pts.push_back({xu[0] - xv[0], xu[1] - xv[1], tri.point(u).z - pv.z});
            for_neighbours(u, [&](std::uint32_t w) {
                if (stamp[w] == gen)
                    return;
                stamp[w] = gen;
                if (surface(w) && dist_xy(tri.xy(w), xv) <= R)
                    queue.push_back(w);
            });
        }
        // 2. fit
        const TwoPlaneFit fit = fit_two_planes(pts, opt);
        if (!fit.ok)
            continue;
        // 3. verdict
        const PlaneFit &A = fit.side[0], &B = fit.side[1];
        const double na = std::sqrt(A.a * A.a + A.b * A.b + 1);
        const double nb = std::sqrt(B.a * B.a + B.b * B.b + 1);
        const double cosang = (A.a * B.a + A.b * B.b + 1) / (na * nb);
        if (!(cosang <= cos_bend))
            continue;
        const double ga = A.a - B.a, gb = A.b - B.b, gc = A.c - B.c;  // f = zA − zB
        const double gl = std::hypot(ga, gb);
        if (!(gl > 0) || std::fabs(gc) / gl > max_offset)
            continue;
        // sense: on side 0 (n·p < offset) a ridge has zA < zB, i.e. f < 0; pick a point of
        // side 0 and one of side 1 along the split normal
        const double probe = std::max(max_offset, R / 2);
        const double p0x = (fit.offset - probe) * fit.nx, p0y = (fit.offset - probe) * fit.ny;
        const double p1x = (fit.offset + probe) * fit.nx, p1y = (fit.offset + probe) * fit.ny;
        const double f0 = ga * p0x + gb * p0y + gc, f1 = ga * p1x + gb * p1y + gc;
        const bool ridge = f0 < 0 && f1 > 0, valley = f0 > 0 && f1 < 0;
        if (!(pv.feature == FeatureKind::Upper ? ridge : valley))
            continue;
        ++res.fitted;
        const std::array<double, 2> dir{-gb / gl, ga / gl};
        res.dir[v] = dir;
        if (!opt.relocate)
            continue;
        // 4. where the crease line crosses v's path
        auto f_at = [&](std::uint32_t u) {
            const auto& xu = tri.xy(u);
            return ga * (xu[0] - xv[0]) + gb * (xu[1] - xv[1]) + gc;
        };
        const double fv = f_at(v);
        if (fv == 0)
            continue;  // on the line already
        bool found = false;
        double best_arc = 0;
        Target tg;
        std::uint32_t starts[2] = {kNone, kNone};
        for_neighbours(v, [&](std::uint32_t w) {
            if (w == starts[0] || w == starts[1] || tri.kind(v, w) != EdgeKind::Path ||
                !surface(w))
                return;
            (starts[0] == kNone ? starts[0] : starts[1]) = w;
        });
        for (std::uint32_t first : starts) {
            if (first == kNone)
                continue;
            std::uint32_t prev = v, cur = first;
            double arc = dist_xy(tri.xy(v), tri.xy(first));
            double fp = fv;
            for (;;) {
                const double fc = f_at(cur);
                if ((fp < 0) != (fc < 0) || fc == 0) {
                    const double len = dist_xy(tri.xy(prev), tri.xy(cur));
                    const double lam = fp / (fp - fc);
                    const double at = arc - len + lam * len;
                    if (at <= max_shift && (!found || at < best_arc)) {
                        found = true;
                        best_arc = at;
                        tg.a = prev;
                        tg.b = cur;
                        tg.lam = lam;
                    }
                    break;
                }
                if (arc > max_shift)
                    break;
                std::uint32_t next = kNone;
                for_neighbours(cur, [&](std::uint32_t w) {
                    if (next == kNone && w != prev && tri.kind(cur, w) == EdgeKind::Path &&
                        surface(w))
                        next = w;
                });
                if (next == kNone)
                    break;
                arc += dist_xy(tri.xy(cur), tri.xy(next));
                prev = cur;
                cur = next;
                fp = fc;
            }
        }
        if (!found)
            continue;
        if (tg.a > tg.b) {
            std::swap(tg.a, tg.b);
            tg.lam = 1 - tg.lam;
        }
        const PathPoint &pa = tri.point(tg.a), &pb = tri.point(tg.b);
        const double len = dist_xy(tri.xy(tg.a), tri.xy(tg.b));
        if (tg.lam * len <= snap) {
            tg.b = tg.a;
        } else if ((1 - tg.lam) * len <= snap) {
            tg.a = tg.b;
        } else {
            const auto &xa = tri.xy(tg.a), &xb = tri.xy(tg.b);
            const double x = xa[0] + tg.lam * (xb[0] - xa[0]) - xv[0];
            const double y = xa[1] + tg.lam * (xb[1] - xa[1]) - xv[1];
            const double z_apex = pv.z + A.a * x + A.b * y + A.c;
            const double z_path = pa.z + tg.lam * (pb.z - pa.z);
            tg.z = std::clamp(z_apex, z_path - max_dz, z_path + max_dz);
            res.capped += tg.z != z_apex;
        }
        if (tg.a == tg.b && tg.a == v)
            continue;  // snapped back onto itself
        tg.src = v;
        tg.dir = dir;
        tg.kind = pv.feature;
        tg.value = pv.value;
        targets.push_back(tg);
    }

    // 5. apply: clear the sources, then mark the targets in (edge, position) order
    for (const auto& t : targets) {
        tri.point(t.src).feature = FeatureKind::None;
        tri.point(t.src).value = 0;
        res.dir[t.src] = {0.0, 0.0};
    }
    std::sort(targets.begin(), targets.end(), [](const Target& x, const Target& y) {
        return std::tie(x.a, x.b, x.lam, x.src) < std::tie(y.a, y.b, y.lam, y.src);
    });
    auto restore = [&](const Target& t) {
        tri.point(t.src).feature = t.kind;
        tri.point(t.src).value = t.value;
        res.dir[t.src] = t.dir;
    };
    auto mark = [&](std::uint32_t u, const Target& t) {
        PathPoint& p = tri.point(u);
        if (p.feature == t.kind) {
            ++res.merged;
            p.value = std::max(p.value, t.value);
            return;
        }
        if (p.feature != FeatureKind::None) {  // the other kind is there: leave it
            restore(t);
            return;
        }
        p.feature = t.kind;
        p.value = t.value;
        if (res.dir.size() <= u)
            res.dir.resize(u + 1, {0.0, 0.0});
        res.dir[u] = t.dir;
    };
    for (std::size_t i = 0; i < targets.size();) {
        const Target& t = targets[i];
        if (t.a == t.b) {
            mark(t.a, t);
            ++res.moved;
            ++i;
            continue;
        }
        // all targets on edge a–b, in position order
        std::size_t j = i;
        while (j < targets.size() && targets[j].a == t.a && targets[j].b == t.b)
            ++j;
        const PathPoint pa = tri.point(t.a), pb = tri.point(t.b);
        const double len = std::hypot(pb.x - pa.x, pb.y - pa.y);
        std::uint32_t from = t.a;
        double last = -1;
        std::uint32_t last_v = kNone;
        for (std::size_t k = i; k < j; ++k) {
            const Target& tk = targets[k];
            if (last_v != kNone && (tk.lam - last) * len <= snap) {
                mark(last_v, tk);
                continue;
            }
            PathPoint p;
            p.x = pa.x + tk.lam * (pb.x - pa.x);
            p.y = pa.y + tk.lam * (pb.y - pa.y);
            p.z = tk.z;
            p.steiner = true;
            const std::uint32_t sv = tri.split_edge(from, t.b, p);
            if (sv == kNone) {
                restore(tk);
                continue;
            }
            ++res.inserted;
            mark(sv, tk);
            from = sv;
            last = tk.lam;
            last_v = sv;
        }
        i = j;
    }
    res.dir.resize(tri.vertex_count(), {0.0, 0.0});
    return res;
}

} // namespace scanpath::features
