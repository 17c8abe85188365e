#include "scanpath/stages/surface_fit.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/fit/evolution.hpp"
#include "scanpath/fit/project.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace scanpath {

using fit::Vec3;

FitPoints collect_points(const std::vector<Path>& paths) {
    FitPoints fp;
    for (const auto& path : paths)
        for (const auto& p : path.points) {
            if (p.inf) {
                ++fp.inf_points;
                fp.inf.push_back({p.x, p.y, p.z});
                continue;
            }
            fp.pts.push_back({p.x, p.y, p.z});
            fp.weight.push_back(1.0 + (p.feature != FeatureKind::None ? p.value : 0.0));
        }
    return fp;
}

fit::Domain fit_domain(const std::vector<Vec3>& pts) {
    if (pts.size() < 3)
        throw InputError("", 0,
                         std::to_string(pts.size()) +
                             " object point(s): a surface needs at least 3 points not on a line");
    double x0 = pts[0].x, x1 = x0, y0 = pts[0].y, y1 = y0;
    double mx = 0, my = 0;
    for (const auto& p : pts) {
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
        mx += p.x;
        my += p.y;
    }
    const double n = static_cast<double>(pts.size());
    mx /= n;
    my /= n;
    // x–y scatter: the smaller principal variance against the larger
    double sxx = 0, syy = 0, sxy = 0;
    for (const auto& p : pts) {
        sxx += (p.x - mx) * (p.x - mx);
        syy += (p.y - my) * (p.y - my);
        sxy += (p.x - mx) * (p.y - my);
    }
    const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
    const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
    const double lo = tr / 2 - disc, hi = tr / 2 + disc;
    if (!(hi > 0) || !(lo > 1e-18 * hi) || !(x1 > x0) || !(y1 > y0))
        throw InputError("", 0,
                         "all " + std::to_string(pts.size()) +
                             " object points lie on a line (or one point) in x-y: no surface "
                             "z = S(x, y) is determined");
    return {x0, y0, x1 - x0, y1 - y0};
}

std::vector<double> place_knots(const std::vector<double>& t, const std::vector<double>& weight,
                                int n, int p, bool adaptive) {
    std::vector<double> k = fit::uniform_knots(n, p);
    const int spans = n - p;
    if (!adaptive || spans < 2 || t.empty())
        return k;
    std::vector<std::size_t> order(t.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return t[a] < t[b]; });
    const double total = std::accumulate(weight.begin(), weight.end(), 0.0);
    const double gap = 0.1 / spans;
    double acc = 0;
    std::size_t r = 0;
    double prev = 0;
    for (int i = 1; i < spans; ++i) {
        const double target = total * i / spans;
        while (r < order.size() && acc + weight[order[r]] < target)
            acc += weight[order[r++]];
        const double q = r < order.size() ? t[order[r]] : 1.0;
        const double hi = 1.0 - gap * (spans - i);
        const double knot = std::clamp(q, prev + gap, hi);
        k[static_cast<std::size_t>(p + i)] = knot;
        prev = knot;
    }
    return k;
}

namespace {

std::vector<std::array<double, 2>> parameters(const fit::Domain& dom,
                                              const std::vector<Vec3>& pts) {
    std::vector<std::array<double, 2>> uv(pts.size());
    for (std::size_t k = 0; k < pts.size(); ++k)
        uv[k] = {std::clamp(dom.u(pts[k].x), 0.0, 1.0), std::clamp(dom.v(pts[k].y), 0.0, 1.0)};
    return uv;
}

std::vector<double> heights(const std::vector<Vec3>& pts) {
    std::vector<double> z(pts.size());
    for (std::size_t k = 0; k < pts.size(); ++k)
        z[k] = pts[k].z;
    return z;
}

// Row weights n_z² (n the unit normal of the current surface at the points' parameters): the
// squared vertical residual times n_z² is the squared 3D distance to first order, so a refit
// with them approaches the orthogonal fit. (Re-projecting the points onto their feet and
// refitting there, Hoschek's correction, was measured too: on the generated piston it did not
// lower the distances, since a height field's control x, y stay where they are.)
std::vector<double> orthogonal_weights(const fit::Surface& s,
                                       const std::vector<std::array<double, 2>>& uv) {
    std::vector<double> w(uv.size());
    for (std::size_t k = 0; k < uv.size(); ++k) {
        const auto d = fit::evaluate_derivs(s, uv[k][0], uv[k][1]);
        const Vec3 nrm = fit::cross(d.su, d.sv);
        const double len2 = fit::dot(nrm, nrm);
        w[k] = len2 > 0 ? std::max(1e-6, nrm.z * nrm.z / len2) : 1.0;
    }
    return w;
}

// The initial least-squares surface, then the orthogonal reweighting rounds.
fit::Surface least_squares(const FitPoints& points, const fit::Domain& dom,
                           const SurfaceFitOptions& opt, fit::LsqStats& stats) {
    const auto uv = parameters(dom, points.pts);
    std::vector<double> tu(uv.size()), tv(uv.size());
    for (std::size_t k = 0; k < uv.size(); ++k) {
        tu[k] = uv[k][0];
        tv[k] = uv[k][1];
    }
    fit::Surface s = fit::make_frame(
        opt.p, opt.q, place_knots(tu, points.weight, opt.n, opt.p, opt.adaptive_knots),
        place_knots(tv, points.weight, opt.m, opt.q, opt.adaptive_knots), {}, dom);
    const auto z = heights(points.pts);
    fit::fit_heights(s, uv, z, opt.smooth, {}, &stats);
    for (int r = 0; r < opt.corrections; ++r)
        fit::fit_heights(s, uv, z, opt.smooth, orthogonal_weights(s, uv), &stats);
    return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

std::vector<double> point_distances(const fit::Surface& s, const fit::Domain& dom,
                                    const std::vector<Vec3>& pts, DistanceStats* stats) {
    std::vector<double> d(pts.size());
    std::size_t bad = 0;
    for (std::size_t k = 0; k < pts.size(); ++k) {
        const auto pr = fit::project_point(s, pts[k], dom.u(pts[k].x), dom.v(pts[k].y));
        d[k] = pr.distance;
        bad += !pr.converged;
    }
    if (stats) {
        DistanceStats st;
        st.count = d.size();
        st.not_converged = bad;
        std::vector<double> a(d.size());
        for (std::size_t k = 0; k < d.size(); ++k) {
            a[k] = std::abs(d[k]);
            st.sum_squares += d[k] * d[k];
            st.mean += a[k];
            st.max = std::max(st.max, a[k]);
        }
        if (!d.empty()) {
            const double n = static_cast<double>(d.size());
            st.mean /= n;
            st.rms = std::sqrt(st.sum_squares / n);
            std::sort(a.begin(), a.end());
            st.p95 = a[std::min(a.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * n)) - 1)];
        }
        *stats = st;
    }
    return d;
}

namespace {

void evolve(const FitPoints& points, const SurfaceFitOptions& opt, FitOutcome& f) {
    fit::EsOptions es;
    es.mu = opt.mu;
    es.lambda = opt.lambda;
    es.generations = opt.generations;
    es.time_limit = opt.time_limit;
    es.seed = opt.seed;
    es.smooth = opt.smooth;
    es.threads = opt.threads;
    es.progress = opt.es_progress;
    const auto t0 = std::chrono::steady_clock::now();
    const fit::EsResult r = fit::evolve_surface(f.surface, f.domain, points.pts, es);
    f.seconds_es = seconds_since(t0);
    f.surface = r.best;
    f.generations = r.generations;
    f.es_start_fitness = r.start_fitness;
    f.es_fitness = r.fitness;
    f.es_stopped_by_time = r.stopped_by_time;
}

} // namespace

namespace {

// Hoschek's parameter correction for a free surface: every point is projected onto the current
// surface (its foot parameters become its parameters), then all three coordinates of the
// control points are refitted there by the same smoothed least squares — x and y as offsets
// from the Greville grid (so the smoothing pulls them back to it where points are missing, not
// together), z as heights. The surface may then fold over x-y a little where the data is steep.
void correct_parameters(fit::Surface& s, const fit::Domain& dom, const std::vector<Vec3>& pts,
                        double smooth, int rounds) {
    std::vector<std::array<double, 2>> uv(pts.size());
    for (std::size_t k = 0; k < pts.size(); ++k)
        uv[k] = {std::clamp(dom.u(pts[k].x), 0.0, 1.0), std::clamp(dom.v(pts[k].y), 0.0, 1.0)};
    const fit::Surface grid = fit::make_frame(s.p, s.q, s.U, s.V, s.w, dom); // z = 0
    std::vector<double> tx(pts.size()), ty(pts.size()), tz(pts.size());
    for (int r = 0; r < rounds; ++r) {
        for (std::size_t k = 0; k < pts.size(); ++k) {
            const auto pr = fit::project_point(s, pts[k], uv[k][0], uv[k][1]);
            uv[k] = {pr.u, pr.v};
            const Vec3 g = fit::evaluate(grid, pr.u, pr.v);
            tx[k] = pts[k].x - g.x;
            ty[k] = pts[k].y - g.y;
            tz[k] = pts[k].z;
        }
        fit::Surface sx = grid, sy = grid;
        fit::fit_heights(sx, uv, tx, smooth, {});
        fit::fit_heights(sy, uv, ty, smooth, {});
        fit::fit_heights(s, uv, tz, smooth, {});
        for (std::size_t k = 0; k < s.ctrl.size(); ++k) {
            s.ctrl[k].x = grid.ctrl[k].x + sx.ctrl[k].z;
            s.ctrl[k].y = grid.ctrl[k].y + sy.ctrl[k].z;
        }
    }
}

} // namespace

FitOutcome fit_surface(const FitPoints& points, const SurfaceFitOptions& opt) {
    FitOutcome f;
    f.domain = fit_domain(points.pts);
    const auto t0 = std::chrono::steady_clock::now();
    f.surface = least_squares(points, f.domain, opt, f.lsq);
    f.seconds_lsq = seconds_since(t0);
    if (opt.evolution)
        evolve(points, opt, f);
    if (opt.parameter_corrections > 0) {
        const auto t1 = std::chrono::steady_clock::now();
        correct_parameters(f.surface, f.domain, points.pts, opt.smooth, opt.parameter_corrections);
        f.seconds_lsq += seconds_since(t1);
    }
    f.distance = point_distances(f.surface, f.domain, points.pts, &f.fit_points);
    return f;
}

namespace {

// Footprint cells of a g × g grid over the domain: occupied by an object point, or next to one
// and free of ∞-points.
std::vector<std::uint8_t> footprint(const fit::Domain& dom, const FitPoints& points, int g) {
    const auto cell = [&](const Vec3& p) -> long {
        const double u = dom.u(p.x), v = dom.v(p.y);
        if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1))
            return -1;
        const int i = std::min(g - 1, static_cast<int>(u * g));
        const int j = std::min(g - 1, static_cast<int>(v * g));
        return static_cast<long>(i) * g + j;
    };
    const std::size_t gg = static_cast<std::size_t>(g) * static_cast<std::size_t>(g);
    std::vector<std::uint8_t> occ(gg, 0), inf(gg, 0);
    for (const auto& p : points.pts)
        if (const long c = cell(p); c >= 0)
            occ[static_cast<std::size_t>(c)] = 1;
    for (const auto& p : points.inf)
        if (const long c = cell(p); c >= 0)
            inf[static_cast<std::size_t>(c)] = 1;
    std::vector<std::uint8_t> keep = occ;
    for (int i = 0; i < g; ++i)
        for (int j = 0; j < g; ++j) {
            const std::size_t c = static_cast<std::size_t>(i) * static_cast<std::size_t>(g) +
                                  static_cast<std::size_t>(j);
            if (occ[c] || inf[c])
                continue;
            for (int di = -1; di <= 1 && !keep[c]; ++di)
                for (int dj = -1; dj <= 1; ++dj) {
                    const int a = i + di, b = j + dj;
                    if (a >= 0 && a < g && b >= 0 && b < g &&
                        occ[static_cast<std::size_t>(a) * static_cast<std::size_t>(g) +
                            static_cast<std::size_t>(b)])
                        keep[c] = 1;
                }
        }
    return keep;
}

} // namespace

MeshData surface_mesh(const fit::Surface& s, const fit::Domain& dom, const FitPoints& points,
                      const StreamHeader& header) {
    const int g = std::clamp(
        static_cast<int>(std::lround(std::sqrt(static_cast<double>(points.pts.size()) / 2))), 4,
        256);
    const int sub = std::max(1, (100 + g - 1) / g); // mesh quads per footprint cell a side
    const int res = g * sub;                        // mesh grid: res × res quads
    const auto keep = footprint(dom, points, g);
    const auto quad_kept = [&](int a, int b) {
        return keep[static_cast<std::size_t>(a / sub) * static_cast<std::size_t>(g) +
                    static_cast<std::size_t>(b / sub)] != 0;
    };
    MeshData mesh;
    mesh.header = header;
    mesh.header.kind = "mesh";
    std::vector<std::int64_t> id(
        static_cast<std::size_t>(res + 1) * static_cast<std::size_t>(res + 1), -1);
    const auto vertex = [&](int a, int b) {
        std::int64_t& v = id[static_cast<std::size_t>(a) * static_cast<std::size_t>(res + 1) +
                             static_cast<std::size_t>(b)];
        if (v < 0) {
            const Vec3 p =
                fit::evaluate(s, static_cast<double>(a) / res, static_cast<double>(b) / res);
            v = static_cast<std::int64_t>(mesh.vertices.size());
            PathPoint pp;
            pp.x = p.x;
            pp.y = p.y;
            pp.z = p.z;
            mesh.vertices.push_back(pp);
        }
        return static_cast<std::uint32_t>(v);
    };
    for (int a = 0; a < res; ++a)
        for (int b = 0; b < res; ++b) {
            if (!quad_kept(a, b))
                continue;
            const auto v00 = vertex(a, b), v10 = vertex(a + 1, b), v11 = vertex(a + 1, b + 1),
                       v01 = vertex(a, b + 1);
            mesh.faces.push_back({v00, v10, v11});
            mesh.faces.push_back({v00, v11, v01});
        }
    return mesh;
}

io::Json distance_json(const DistanceStats& d) {
    io::Json j = io::Json::object();
    j["points"] = static_cast<unsigned long long>(d.count);
    j["rms"] = d.rms;
    j["mean"] = d.mean;
    j["max"] = d.max;
    j["p95"] = d.p95;
    j["sum_squares"] = d.sum_squares;
    if (d.not_converged)
        j["projections_not_converged"] = static_cast<unsigned long long>(d.not_converged);
    return j;
}

namespace {

io::Json numbers(const std::vector<double>& v) {
    io::Json a = io::Json::array();
    for (double x : v)
        a.push_back(x);
    return a;
}

} // namespace

io::Json fit_json(const FitOutcome& f, const SurfaceFitOptions& opt, const FitPoints& points) {
    io::Json j = io::Json::object();
    const auto& s = f.surface;
    j["net"] = numbers({static_cast<double>(s.n), static_cast<double>(s.m)});
    j["degree"] = numbers({static_cast<double>(s.p), static_cast<double>(s.q)});
    j["knots_mode"] = opt.adaptive_knots ? "adaptive" : "uniform";
    j["knots_u"] = numbers(s.U);
    j["knots_v"] = numbers(s.V);
    const auto [wlo, whi] = std::minmax_element(s.w.begin(), s.w.end());
    j["weights_min"] = *wlo;
    j["weights_max"] = *whi;
    j["rational"] = s.rational();
    j["domain"] =
        numbers({f.domain.x0, f.domain.y0, f.domain.x0 + f.domain.sx, f.domain.y0 + f.domain.sy});
    j["object_points"] = static_cast<unsigned long long>(points.pts.size());
    j["inf_points_left_out"] = static_cast<unsigned long long>(points.inf_points);
    j["smooth"] = opt.smooth;
    j["lambda"] = f.lsq.lambda;
    j["condition_estimate"] = f.lsq.condition;
    j["controls_without_points"] = static_cast<unsigned long long>(f.lsq.empty_controls);
    j["corrections"] = opt.corrections;
    j["parameter_corrections"] = opt.parameter_corrections;
    j["distance"] = distance_json(f.fit_points);
    j["distance_metric"] = "3d point-surface (Newton projection)";
    j["seconds_least_squares"] = f.seconds_lsq;
    // S on a 5 × 5 parameter grid, for checking what a CAD system reads from the file
    io::Json samples = io::Json::array();
    for (int a = 0; a < 5; ++a)
        for (int b = 0; b < 5; ++b) {
            const double u = 0.05 + 0.225 * a, v = 0.1 + 0.2 * b;
            const Vec3 p = fit::evaluate(s, u, v);
            samples.push_back(numbers({u, v, p.x, p.y, p.z}));
        }
    j["samples_uvxyz"] = std::move(samples);
    if (opt.evolution) {
        io::Json es = io::Json::object();
        es["mu"] = opt.mu;
        es["lambda"] = opt.lambda;
        es["seed"] = static_cast<unsigned long long>(opt.seed);
        es["generations"] = f.generations;
        es["fitness_start"] = f.es_start_fitness;
        es["fitness"] = f.es_fitness;
        es["seconds"] = f.seconds_es;
        es["stopped_by"] = f.es_stopped_by_time ? "time limit" : "generations";
        j["evolution"] = std::move(es);
    }
    return j;
}

} // namespace scanpath
