#include "scanpath/features/mesh_accuracy.hpp"

#include "scanpath/trim/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace scanpath::features {

namespace {

constexpr double kPi = 3.14159265358979323846;
using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const V3& a, const V3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 cross(const V3& a, const V3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const V3& a) {
    return std::sqrt(dot(a, a));
}
V3 pos(const PathPoint& p) {
    return {p.x, p.y, p.z};
}

double seg_dist3(const V3& p, const V3& a, const V3& b) {
    const V3 u = sub(b, a), w = sub(p, a);
    const double l2 = dot(u, u);
    const double t = l2 > 0 ? std::clamp(dot(w, u) / l2, 0.0, 1.0) : 0.0;
    const V3 d{w[0] - t * u[0], w[1] - t * u[1], w[2] - t * u[2]};
    return norm(d);
}

double seg_dist2(double px, double py, double ax, double ay, double bx, double by) {
    const double ux = bx - ax, uy = by - ay;
    const double l2 = ux * ux + uy * uy;
    const double t = l2 > 0 ? std::clamp(((px - ax) * ux + (py - ay) * uy) / l2, 0.0, 1.0) : 0.0;
    return std::hypot(px - ax - t * ux, py - ay - t * uy);
}

// Uniform x–y grid of segments (index lists per cell).
class SegGrid {
public:
    SegGrid(const std::vector<std::array<V3, 2>>& segs, double cell) : segs_(segs), cell_(cell) {
        for (std::uint32_t k = 0; k < segs.size(); ++k) {
            const auto& s = segs[k];
            const auto [x0, y0] = key(std::min(s[0][0], s[1][0]), std::min(s[0][1], s[1][1]));
            const auto [x1, y1] = key(std::max(s[0][0], s[1][0]), std::max(s[0][1], s[1][1]));
            for (long long i = x0; i <= x1; ++i)
                for (long long j = y0; j <= y1; ++j)
                    cells_[{i, j}].push_back(k);
        }
    }
    std::pair<long long, long long> key(double x, double y) const {
        return {static_cast<long long>(std::floor(x / cell_)),
                static_cast<long long>(std::floor(y / cell_))};
    }
    // Segments in the cells within `r` cells of (x, y).
    template <class F> void near(double x, double y, int r, F&& f) const {
        const auto [i, j] = key(x, y);
        for (long long a = i - r; a <= i + r; ++a)
            for (long long b = j - r; b <= j + r; ++b) {
                auto it = cells_.find({a, b});
                if (it == cells_.end())
                    continue;
                for (auto k : it->second)
                    f(k);
            }
    }
    // Nearest segment's x–y distance (ring search; exact once a hit is within the ring).
    double nearest2(double x, double y) const {
        if (segs_.empty())
            return 0;
        double best = -1;
        for (int r = 0; r < 1 << 20; r = r ? 2 * r : 1) {
            near(x, y, r, [&](std::uint32_t k) {
                const auto& s = segs_[k];
                const double d = seg_dist2(x, y, s[0][0], s[0][1], s[1][0], s[1][1]);
                if (best < 0 || d < best)
                    best = d;
            });
            if (best >= 0 && best <= r * cell_)
                return best;
            if (r > 4096) { // far away from everything: brute force
                for (const auto& s : segs_) {
                    const double d = seg_dist2(x, y, s[0][0], s[0][1], s[1][0], s[1][1]);
                    if (best < 0 || d < best)
                        best = d;
                }
                return best;
            }
        }
        return best;
    }

private:
    const std::vector<std::array<V3, 2>>& segs_;
    double cell_;
    std::map<std::pair<long long, long long>, std::vector<std::uint32_t>> cells_;
};

std::vector<std::array<V3, 2>> curve_segments(const std::vector<TruthCurve>& cs) {
    std::vector<std::array<V3, 2>> out;
    for (const auto& c : cs) {
        const std::size_t n = c.pts.size();
        for (std::size_t i = 0; i + 1 < n; ++i)
            out.push_back({c.pts[i], c.pts[i + 1]});
        if (c.closed && n > 2)
            out.push_back({c.pts[n - 1], c.pts[0]});
    }
    return out;
}

V3 face_normal(const MeshData& m, const std::array<std::uint32_t, 3>& f) {
    const V3 a = pos(m.vertices[f[0]]), b = pos(m.vertices[f[1]]), c = pos(m.vertices[f[2]]);
    V3 n = cross(sub(b, a), sub(c, a));
    const double l = norm(n);
    if (l > 0)
        n = {n[0] / l, n[1] / l, n[2] / l};
    return n;
}

} // namespace

CreaseCoverage crease_coverage(const MeshData& m, const std::vector<TruthCurve>& creases,
                               const CreaseCoverageOptions& opt) {
    CreaseCoverage res;
    if (!(opt.radius > 0))
        return res;
    // Interior edges with their dihedral angle.
    std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> he;
    for (std::uint32_t f = 0; f < m.faces.size(); ++f)
        for (int i = 0; i < 3; ++i) {
            const auto a = m.faces[f][i], b = m.faces[f][(i + 1) % 3];
            he.emplace_back(std::min(a, b), std::max(a, b), f);
        }
    std::sort(he.begin(), he.end());
    const double cos_dih = std::cos(opt.min_dihedral_deg * kPi / 180);
    std::vector<std::array<V3, 2>> sharp, blunt;
    for (std::size_t k = 0; k + 1 < he.size(); ++k) {
        if (std::get<0>(he[k]) != std::get<0>(he[k + 1]) ||
            std::get<1>(he[k]) != std::get<1>(he[k + 1]))
            continue;
        const V3 n1 = face_normal(m, m.faces[std::get<2>(he[k])]);
        const V3 n2 = face_normal(m, m.faces[std::get<2>(he[k + 1])]);
        (dot(n1, n2) < cos_dih ? sharp : blunt)
            .push_back({pos(m.vertices[std::get<0>(he[k])]), pos(m.vertices[std::get<1>(he[k])])});
        ++k;
    }
    res.sharp_edges = sharp.size();
    SegGrid grid(sharp, 2 * opt.radius);
    SegGrid blunt_grid(blunt, 2 * opt.radius);
    const double cos_ang = std::cos(opt.max_angle_deg * kPi / 180);
    const double step = opt.step > 0 ? opt.step : opt.radius / 4;
    res.curve_length.assign(creases.size(), 0);
    res.curve_covered.assign(creases.size(), 0);
    for (std::size_t ci = 0; ci < creases.size(); ++ci)
        for (const auto& s : curve_segments({creases[ci]})) {
            const V3 d = sub(s[1], s[0]);
            const double len = norm(d);
            if (!(len > 0))
                continue;
            const V3 t{d[0] / len, d[1] / len, d[2] / len};
            const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
            for (int i = 0; i < n; ++i) {
                const double u = (i + 0.5) / n;
                const V3 p{s[0][0] + u * d[0], s[0][1] + u * d[1], s[0][2] + u * d[2]};
                bool hit = false;
                grid.near(p[0], p[1], 1, [&](std::uint32_t k) {
                    if (hit)
                        return;
                    const auto& e = sharp[k];
                    const V3 ed = sub(e[1], e[0]);
                    const double el = norm(ed);
                    if (!(el > 0) || std::fabs(dot(ed, t)) / el < cos_ang)
                        return;
                    if (seg_dist3(p, e[0], e[1]) <= opt.radius)
                        hit = true;
                });
                res.length += len / n;
                res.curve_length[ci] += len / n;
                if (hit) {
                    res.covered += len / n;
                    res.curve_covered[ci] += len / n;
                    continue;
                }
                bool sharp_near = false, along = false;
                grid.near(p[0], p[1], 1, [&](std::uint32_t k) {
                    sharp_near = sharp_near || seg_dist3(p, sharp[k][0], sharp[k][1]) <= opt.radius;
                });
                blunt_grid.near(p[0], p[1], 1, [&](std::uint32_t k) {
                    const auto& e = blunt[k];
                    const V3 ed = sub(e[1], e[0]);
                    const double el = norm(ed);
                    along = along || (el > 0 && std::fabs(dot(ed, t)) / el >= cos_ang &&
                                      seg_dist3(p, e[0], e[1]) <= opt.radius);
                });
                (along        ? res.along_not_sharp
                 : sharp_near ? res.sharp_not_along
                              : res.neither) += len / n;
            }
        }
    res.fraction = res.length > 0 ? res.covered / res.length : 0;
    return res;
}

BoundaryError boundary_error(const MeshData& m, const std::vector<TruthCurve>& outline,
                             const std::function<bool(double, double)>& on_object, double tolerance,
                             double step) {
    BoundaryError res;
    const auto segs = curve_segments(outline);
    double cell = step > 0 ? 4 * step : 1;
    // Samples can lie far from the outline (an untrimmed hull): a cell of 1/32 of the
    // outline's extent keeps the ring search short (the search is exact for any cell).
    double ext = 0;
    for (const auto& sg : segs)
        for (const auto& q : sg)
            ext = std::max({ext, std::fabs(q[0] - segs[0][0][0]), std::fabs(q[1] - segs[0][0][1])});
    SegGrid grid(segs, std::max(cell, ext / 32));
    const auto loops = trim::boundary_loops(m);
    res.loops = loops.size();
    double wsum = 0, dsum = 0;
    for (const auto& l : loops)
        for (std::size_t i = 0; i < l.size(); ++i) {
            const auto &a = m.vertices[l[i]], &b = m.vertices[l[(i + 1) % l.size()]];
            const double len = std::hypot(b.x - a.x, b.y - a.y);
            res.boundary_length += len;
            const int n = std::max(1, static_cast<int>(std::ceil(len / (step > 0 ? step : 1))));
            for (int k = 0; k < n; ++k) {
                const double u = (k + 0.5) / n;
                const double x = a.x + u * (b.x - a.x), y = a.y + u * (b.y - a.y);
                const double d = segs.empty() ? 0 : grid.nearest2(x, y);
                dsum += d * len / n;
                wsum += len / n;
                res.max_distance = std::max(res.max_distance, d);
            }
        }
    res.mean_distance = wsum > 0 ? dsum / wsum : 0;
    // Area off the footprint: 10 samples per face.

    static const double kBary[10][2] = {{1. / 3, 1. / 3}, {0.1, 0.1},  {0.8, 0.1},   {0.1, 0.8},
                                        {0.45, 0.1},      {0.1, 0.45}, {0.45, 0.45}, {0.25, 0.6},
                                        {0.6, 0.25},      {0.15, 0.25}};
    for (const auto& f : m.faces) {
        const auto &A = m.vertices[f[0]], &B = m.vertices[f[1]], &C = m.vertices[f[2]];
        const double area = std::fabs((B.x - A.x) * (C.y - A.y) - (B.y - A.y) * (C.x - A.x)) / 2;
        res.area += area;
        for (const auto& bc : kBary) {
            const double x = A.x + bc[0] * (B.x - A.x) + bc[1] * (C.x - A.x);
            const double y = A.y + bc[0] * (B.y - A.y) + bc[1] * (C.y - A.y);
            if (on_object(x, y))
                continue;
            res.outside_area += area / 10;
            const double d = segs.empty() ? 0 : grid.nearest2(x, y);
            res.outside_max = std::max(res.outside_max, d);
            if (d > tolerance)
                res.outside_beyond += area / 10;
        }
    }
    return res;
}

VerticalError vertical_error(const MeshData& m, const std::function<double(double, double)>& height,
                             const std::function<bool(double, double)>& only) {
    VerticalError res;
    double s2 = 0, sa2 = 0, sa = 0;
    for (const auto& f : m.faces) {
        const auto &A = m.vertices[f[0]], &B = m.vertices[f[1]], &C = m.vertices[f[2]];
        const double x = (A.x + B.x + C.x) / 3, y = (A.y + B.y + C.y) / 3,
                     z = (A.z + B.z + C.z) / 3;
        if (only && !only(x, y))
            continue;
        const double e = z - height(x, y);
        const double area = std::fabs((B.x - A.x) * (C.y - A.y) - (B.y - A.y) * (C.x - A.x)) / 2;
        ++res.faces;
        s2 += e * e;
        sa2 += area * e * e;
        sa += area;
        res.max_abs = std::max(res.max_abs, std::fabs(e));
    }
    res.rms = res.faces ? std::sqrt(s2 / static_cast<double>(res.faces)) : 0;
    res.rms_area = sa > 0 ? std::sqrt(sa2 / sa) : 0;
    return res;
}

} // namespace scanpath::features
