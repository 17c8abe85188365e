// scan_frame.cpp — SPEC §9: the frame --frame names, with what it leaves open estimated.
#include "scanpath/geom/scan_frame.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace scanpath::geom {

namespace {

using P3 = std::array<double, 3>;

double dist3(const P3& a, const P3& b) {
    return std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                     (b[2] - a[2]) * (b[2] - a[2]));
}

double median_of(std::vector<double>& v) {
    if (v.empty())
        return 0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

std::size_t stride_for(std::size_t n, std::size_t at_most) {
    return std::max<std::size_t>(1, (n + at_most - 1) / std::max<std::size_t>(1, at_most));
}

// Median 3-D step between consecutive points (sampled).
double median_step(const std::vector<P3>& pts) {
    std::vector<double> st;
    const std::size_t s = stride_for(pts.size(), 1000000);
    for (std::size_t i = 0; i + 1 < pts.size(); i += s)
        st.push_back(dist3(pts[i], pts[i + 1]));
    return median_of(st);
}

P3 centroid(const std::vector<P3>& pts) {
    P3 c{0, 0, 0};
    for (const auto& p : pts)
        for (int k = 0; k < 3; ++k)
            c[k] += p[k];
    const double n = std::max<double>(1, static_cast<double>(pts.size()));
    return {c[0] / n, c[1] / n, c[2] / n};
}

// The eigenvector of the smallest (largest) eigenvalue of a symmetric 3×3 matrix.
P3 eigen_axis(const Eigen::Matrix3d& m, bool largest) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
    const Eigen::Vector3d v = es.eigenvectors().col(largest ? 2 : 0);
    return {v[0], v[1], v[2]};
}

// Least-variance direction of the points (sampled covariance).
P3 least_variance_axis(const std::vector<P3>& pts, const P3& c) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    const std::size_t s = stride_for(pts.size(), 1000000);
    for (std::size_t i = 0; i < pts.size(); i += s) {
        const Eigen::Vector3d d(pts[i][0] - c[0], pts[i][1] - c[1], pts[i][2] - c[2]);
        m += d * d.transpose();
    }
    return eigen_axis(m, false);
}

// A hash grid over a subsample of the points: cells sorted by key, looked up by binary search.
struct SampleGrid {
    double cell = 1;
    P3 lo{0, 0, 0};
    std::vector<std::pair<std::uint64_t, std::uint32_t>> items; // (cell key, point index)

    static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
        const auto m = [](std::int64_t v) { return static_cast<std::uint64_t>(v & 0x1fffff); };
        return m(x) << 42 | m(y) << 21 | m(z);
    }
    std::int64_t coord(double v, int k) const {
        return static_cast<std::int64_t>(std::floor((v - lo[k]) / cell));
    }
    template <class F> void for_near(const P3& p, F&& f) const {
        const std::int64_t cx = coord(p[0], 0), cy = coord(p[1], 1), cz = coord(p[2], 2);
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
                for (std::int64_t dz = -1; dz <= 1; ++dz) {
                    const std::uint64_t k = key(cx + dx, cy + dy, cz + dz);
                    auto it = std::lower_bound(items.begin(), items.end(),
                                               std::make_pair(k, std::uint32_t{0}));
                    for (; it != items.end() && it->first == k; ++it)
                        f(it->second);
                }
    }
};

// The principal axis of local surface normals (sign-free: the largest eigenvector of Σ n nᵀ).
// Returns false when too few samples have a neighbourhood.
bool dominant_normal(const std::vector<P3>& pts, double step, P3& axis) {
    const std::size_t n = pts.size();
    const std::size_t g = stride_for(n, 200000);
    SampleGrid grid;
    grid.cell = 3.0 * step * std::sqrt(static_cast<double>(g));
    if (!(grid.cell > 0) || !std::isfinite(grid.cell))
        return false;
    grid.lo = pts[0];
    for (const auto& p : pts)
        for (int k = 0; k < 3; ++k)
            grid.lo[k] = std::min(grid.lo[k], p[k]);
    for (std::size_t i = 0; i < n; i += g)
        grid.items.emplace_back(SampleGrid::key(grid.coord(pts[i][0], 0), grid.coord(pts[i][1], 1),
                                                grid.coord(pts[i][2], 2)),
                                static_cast<std::uint32_t>(i));
    std::sort(grid.items.begin(), grid.items.end());
    Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
    std::size_t used = 0;
    const std::size_t s = stride_for(grid.items.size(), 4096);
    const double r2 = grid.cell * grid.cell;
    for (std::size_t j = 0; j < grid.items.size(); j += s) {
        const P3& p = pts[grid.items[j].second];
        Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        std::size_t k = 0;
        grid.for_near(p, [&](std::uint32_t q) {
            const Eigen::Vector3d d(pts[q][0] - p[0], pts[q][1] - p[1], pts[q][2] - p[2]);
            if (d.squaredNorm() <= r2) {
                C += d * d.transpose();
                sum += d;
                ++k;
            }
        });
        if (k < 6)
            continue;
        const Eigen::Vector3d mean = sum / static_cast<double>(k);
        C -= static_cast<double>(k) * mean * mean.transpose();
        const P3 nv = eigen_axis(C, false);
        const Eigen::Vector3d e(nv[0], nv[1], nv[2]);
        N += e * e.transpose();
        ++used;
    }
    if (used < 16)
        return false;
    axis = eigen_axis(N, true);
    return true;
}

// A view axis pointing towards the scanner's side: up (+z) when it is far from horizontal,
// else towards the world origin (where a scanner's own frame has its centre), else the first
// non-zero component positive.
P3 orient_view_axis(P3 a, const P3& c) {
    double s = 0;
    if (std::fabs(a[2]) >= 0.2)
        s = a[2];
    else
        s = -(a[0] * c[0] + a[1] * c[1] + a[2] * c[2]);
    for (int k = 0; s == 0 && k < 3; ++k)
        s = a[k];
    if (s < 0)
        a = {-a[0], -a[1], -a[2]};
    return a;
}

// Circular mean azimuth of the points about o in the plane ⟂ up (of the frame `base`), and the
// median of `measure` (range or radial distance).
void azimuth_and_scale(const std::vector<P3>& pts, const Frame& base, bool spherical, double& zero,
                       double& r0) {
    double sc = 0, ss = 0;
    std::vector<double> r;
    const std::size_t s = stride_for(pts.size(), 1000000);
    for (std::size_t i = 0; i < pts.size(); i += s) {
        const P3 l = base.to_frame(pts[i]); // a view frame: local coordinates about o
        const double rh = std::hypot(l[0], l[1]);
        if (rh > 0) {
            sc += l[0] / rh;
            ss += l[1] / rh;
        }
        r.push_back(spherical ? std::sqrt(rh * rh + l[2] * l[2]) : rh);
    }
    zero = (sc == 0 && ss == 0) ? 0.0 : std::atan2(ss, sc);
    r0 = median_of(r);
    if (!(r0 > 0))
        r0 = 1;
}

Frame about_axis(const std::vector<P3>& pts, const P3& origin, const P3& axis, bool spherical) {
    Frame base = view_frame(axis);
    base.origin = origin;
    double zero = 0, r0 = 1;
    azimuth_and_scale(pts, base, spherical, zero, r0);
    return spherical ? spherical_frame(origin, axis, zero, r0)
                     : cylindrical_frame(origin, axis, zero, r0);
}

bool origin_outside(const std::vector<P3>& pts) {
    P3 lo = pts[0], hi = pts[0];
    for (const auto& p : pts)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], p[k]);
            hi[k] = std::max(hi[k], p[k]);
        }
    for (int k = 0; k < 3; ++k)
        if (lo[k] > 0 || hi[k] < 0)
            return true;
    return false;
}

// The fraction of consecutive steps that follow a TLS sweep in the spherical frame f: along one
// angle only (the other changing by at most a tenth as much) by the scan's regular angular step
// (within 2% of the median such step). Terrestrial scanners step their mirror by a fixed
// angle, so nearly all steps do; planar rasters seen from an origin do not.
double sweep_fraction(const std::vector<P3>& pts, const Frame& f) {
    const std::size_t n = pts.size();
    const std::size_t s = stride_for(n > 0 ? n - 1 : 0, 1000000);
    std::vector<double> main;
    std::size_t steps = 0;
    for (std::size_t i = 0; i + 1 < n; i += s) {
        const P3 a = f.to_frame(pts[i]), b = f.to_frame(pts[i + 1]);
        const double du = std::fabs(b[0] - a[0]), dv = std::fabs(b[1] - a[1]);
        ++steps;
        const double hi = std::max(du, dv), lo = std::min(du, dv);
        if (hi > 0 && lo <= 0.1 * hi)
            main.push_back(hi);
    }
    if (main.empty() || steps == 0)
        return 0;
    std::vector<double> sorted = main;
    const double med = median_of(sorted);
    std::size_t regular = 0;
    for (double m : main)
        regular += std::fabs(m - med) <= 0.02 * med;
    return static_cast<double>(regular) / static_cast<double>(steps);
}

struct Candidate {
    const char* name;
    Frame frame;
    double score = 1;
};

// How unevenly a range image's beams step across the footprint of the view axis a: in the
// scanner's own view the beams are parallel and step by the grid spacing whatever the depth
// changes between them (a depth jump only moves along a), so the footprint steps |s − (s·a)a|
// of consecutive points are all equal; seen along another axis they grow with every depth
// change. Returns the mean of min(|f − g|, g) / g (g the median footprint step; row changes
// count as one spacing whatever their length). Steps are given as 3-D vectors.
double footprint_spread(const std::vector<P3>& steps, const P3& a) {
    std::vector<double> f;
    f.reserve(steps.size());
    for (const auto& st : steps) {
        const double d = st[0] * a[0] + st[1] * a[1] + st[2] * a[2];
        const double l2 = st[0] * st[0] + st[1] * st[1] + st[2] * st[2] - d * d;
        if (l2 > 0)
            f.push_back(std::sqrt(l2));
    }
    if (f.empty())
        return 1;
    std::vector<double> sorted = f;
    const double g = median_of(sorted);
    if (!(g > 0))
        return 1;
    double sum = 0;
    for (double x : f)
        sum += std::min(std::fabs(x - g), g); // row changes count as one spacing
    return sum / (static_cast<double>(f.size()) * g);
}

// The view axis near a0 with the most even footprint steps (footprint_spread): a descent over
// the eight compass directions about the axis with steps from 8° down to 1/32°. Deterministic; ≤
// 200k sampled steps.
P3 refine_view_axis(const std::vector<P3>& pts, P3 a) {
    std::vector<P3> steps;
    const std::size_t s = stride_for(pts.size() > 0 ? pts.size() - 1 : 0, 200000);
    for (std::size_t i = 0; i + 1 < pts.size(); i += s)
        steps.push_back(
            {pts[i + 1][0] - pts[i][0], pts[i + 1][1] - pts[i][1], pts[i + 1][2] - pts[i][2]});
    double best = footprint_spread(steps, a);
    for (double deg = 8; deg >= 1.0 / 32; deg /= 2) {
        const double t = std::tan(deg * M_PI / 180.0);
        for (int iter = 0; iter < 50; ++iter) {
            const Frame f = view_frame(a); // e1, e2 ⟂ a
            bool moved = false;
            for (int k = 0; k < 8; ++k) { // the eight compass directions about a
                const double c = std::cos(k * M_PI / 4) * t, sn = std::sin(k * M_PI / 4) * t;
                const double* e1 = &f.rotation[0];
                const double* e2 = &f.rotation[3];
                P3 b{a[0] + c * e1[0] + sn * e2[0], a[1] + c * e1[1] + sn * e2[1],
                     a[2] + c * e1[2] + sn * e2[2]};
                const double n = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
                b = {b[0] / n, b[1] / n, b[2] / n};
                const double v = footprint_spread(steps, b);
                if (v < best) {
                    best = v;
                    a = b;
                    moved = true;
                }
            }
            if (!moved)
                break;
        }
    }
    return a;
}

Frame choose_auto(const std::vector<P3>& pts, io::Json* report) {
    std::vector<Candidate> cand;
    cand.push_back({"xy", Frame{}});
    const P3 c = centroid(pts);
    cand.push_back(
        {"least-variance", view_frame(orient_view_axis(least_variance_axis(pts, c), c))});
    P3 na{0, 0, 1};
    if (dominant_normal(pts, median_step(pts), na))
        cand.push_back({"normals", view_frame(orient_view_axis(na, c))});
    if (origin_outside(pts))
        cand.push_back({"spherical", about_axis(pts, {0, 0, 0}, {0, 0, 1}, true)});
    for (auto& k : cand)
        k.score = steep_step_fraction(pts, k.frame) + fold_fraction(pts, k.frame);
    const Candidate* chosen = nullptr;
    // TLS sweeps about the origin: the scanner's own frame, whatever the steepness (a ground
    // seen at grazing angles is steep there, but its sweeps are the scan's paths).
    double sweeps = 0;
    for (const auto& k : cand)
        if (std::string_view(k.name) == "spherical") {
            sweeps = sweep_fraction(pts, k.frame);
            if (sweeps >= 0.7)
                chosen = &k;
        }
    // Otherwise a planar frame: xy unless a view axis more than 10° from z makes the scan lines
    // clearly less steep and folded (walls probed from above are steep in every frame; a range
    // image seen along another axis folds in x-y at its depth jumps). Axes within 10° of z
    // are x-y for this purpose: the same height field, and the same bytes as without frames.
    const double kNearZ = std::cos(10.0 * M_PI / 180.0);
    auto planar = [&](const Candidate& k) {
        return k.frame.kind == FrameKind::Xy ||
               (k.frame.kind == FrameKind::View && std::fabs(k.frame.axis()[2]) < kNearZ);
    };
    double best_planar = 1;
    for (const auto& k : cand)
        if (planar(k))
            best_planar = std::min(best_planar, k.score);
    if (!chosen && cand[0].score <= best_planar + std::max(0.005, 0.1 * best_planar))
        chosen = &cand[0];
    for (const auto& k : cand)
        if (!chosen && planar(k) && k.score == best_planar)
            chosen = &k;
    if (report) {
        auto& r = (*report)["auto"];
        auto& list = r["candidates"];
        list = io::Json::array();
        for (const auto& k : cand) {
            io::Json e;
            e["name"] = k.name;
            e["frame"] = k.frame.describe();
            e["score"] = k.score;
            list.push_back(std::move(e));
        }
        r["tls_sweep_fraction"] = sweeps;
        r["chosen"] = chosen->name;
    }
    if (chosen->frame.kind == FrameKind::View) {
        // A range image: the axis along which its beams step evenly (the estimate is only
        // the least-variance or normal direction of the object).
        const P3 c = centroid(pts);
        const Frame refined =
            view_frame(orient_view_axis(refine_view_axis(pts, chosen->frame.axis()), c));
        if (report)
            (*report)["auto"]["refined"] = refined.describe();
        return refined;
    }
    return chosen->frame;
}

} // namespace

double steep_step_fraction(const std::vector<P3>& pts, const Frame& f) {
    const std::size_t n = pts.size();
    if (n < 2)
        return 0;
    const double lim = 3.0 * median_step(pts);
    const std::size_t s = stride_for(n - 1, 1000000);
    std::size_t steps = 0, steep = 0;
    for (std::size_t i = 0; i + 1 < n; i += s) {
        const double l3 = dist3(pts[i], pts[i + 1]);
        if (!(l3 > 0) || l3 > lim)
            continue;
        const P3 a = f.to_frame(pts[i]), b = f.to_frame(pts[i + 1]);
        const double lf = std::hypot(b[0] - a[0], b[1] - a[1]);
        ++steps;
        steep += lf < 0.25 * l3;
    }
    return steps ? static_cast<double>(steep) / static_cast<double>(steps) : 0.0;
}

double fold_fraction(const std::vector<P3>& pts, const Frame& f) {
    const std::size_t n = pts.size();
    if (n < 3)
        return 0;
    const double lim = 3.0 * median_step(pts);
    const std::size_t s = stride_for(n - 2, 1000000);
    std::size_t pairs = 0, folds = 0;
    for (std::size_t i = 0; i + 2 < n; i += s) {
        if (!(dist3(pts[i], pts[i + 1]) <= lim) || !(dist3(pts[i + 1], pts[i + 2]) <= lim))
            continue;
        const P3 a = f.to_frame(pts[i]), b = f.to_frame(pts[i + 1]), c = f.to_frame(pts[i + 2]);
        const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
        if ((ux == 0 && uy == 0) || (vx == 0 && vy == 0))
            continue;
        ++pairs;
        folds += ux * vx + uy * vy < 0;
    }
    return pairs ? static_cast<double>(folds) / static_cast<double>(pairs) : 0.0;
}

Frame resolve_frame(const std::vector<P3>& pts, const FrameRequest& req, io::Json* report) {
    using K = FrameRequest::Kind;
    Frame f;
    switch (req.kind) {
    case K::Xy:
        break;
    case K::View:
        f = view_frame(req.axis);
        break;
    case K::Spherical:
        if (!pts.empty())
            f = about_axis(pts, req.have_origin ? req.origin : P3{0, 0, 0}, {0, 0, 1}, true);
        else
            f = spherical_frame(req.origin, {0, 0, 1}, 0, 1);
        break;
    case K::Cylindrical:
        if (!pts.empty())
            f = about_axis(pts, req.origin, req.axis, false);
        else
            f = cylindrical_frame(req.origin, req.axis, 0, 1);
        break;
    case K::Auto:
        if (pts.size() >= 16)
            f = choose_auto(pts, report);
        break;
    }
    if (report && req.kind != K::Xy) {
        (*report)["frame"] = f.describe();
        if (!f.identity())
            (*report)["steep_fraction"] = steep_step_fraction(pts, f);
    }
    return f;
}

} // namespace scanpath::geom
