// tls.cpp: the scanner models of tls.hpp — scene construction, beam grid, returns (mixed
// pixels, dropouts, range noise), path and segment truth, visible creases and silhouettes.
#include "scanpath/synth/tls.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/synth/rng.hpp"
#include "scanpath/synth/scene_truth.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace scanpath::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxBeams = 5e7;
constexpr int kProbe = 64;                              // probe grid for the derived step
constexpr double kJoinReach = 20; // hits on adjacent faces join within this many lateral
                                  // spacings (1 / sin 3 deg: a face seen 3 deg from grazing)
constexpr std::uint64_t kBeamStream = 0x6265616DULL;    // "beam": dropout and mixed draws
constexpr std::uint64_t kRangeStream = 0x72616E6765ULL; // "range": range noise

double deg(double d) {
    return d * kPi / 180.0;
}

// ---- scenes ---------------------------------------------------------------------------------

// Faces in the scanner's local frame are mapped to the world by `to_world` (points) and
// `dir_world` (vectors).
struct Placement {
    V3 o, f, l, u;
    V3 point(const V3& p) const {
        return v_add(o, v_add(v_mul(f, p[0]), v_add(v_mul(l, p[1]), v_mul(u, p[2]))));
    }
    V3 dir(const V3& v) const {
        return v_add(v_mul(f, v[0]), v_add(v_mul(l, v[1]), v_mul(u, v[2])));
    }
};

// An axis-aligned box [lo, hi] (in `pl`'s frame) as rectangles, sides -x, +x, -y, +y, -z, +z;
// side `skip` (-1: none) is left out: the box stands on face `mount` there, and the edges
// around it are concave creases with `mount`. Every two present sides that are not opposite
// are adjacent, their common edge a convex crease. Returns the face ids by side (0 = left out).
std::array<int, 6> add_box(RayScene& sc, std::vector<SceneEdge>& edges, const Placement& pl,
                           const V3& lo, const V3& hi, int skip, int mount,
                           const std::string& name) {
    const V3 e[3] = {{hi[0] - lo[0], 0, 0}, {0, hi[1] - lo[1], 0}, {0, 0, hi[2] - lo[2]}};
    static const char* side_name[6] = {"-x", "+x", "-y", "+y", "-z", "+z"};
    auto at = [](const V3& v, int i) { return v[static_cast<std::size_t>(i)]; };
    std::array<int, 6> id{};
    for (int s = 0; s < 6; ++s) {
        const int ax = s / 2;
        V3 p = lo;
        V3 n{0, 0, 0};
        n[static_cast<std::size_t>(ax)] = (s % 2 == 0) ? -1 : 1;
        p[static_cast<std::size_t>(ax)] = (s % 2 == 1) ? at(hi, ax) : at(lo, ax);
        if (s != skip) {
            id[static_cast<std::size_t>(s)] =
                sc.add_rect(name + side_name[s], pl.point(p), pl.dir(e[(ax + 1) % 3]),
                            pl.dir(e[(ax + 2) % 3]), pl.dir(n));
        }
    }
    for (int s = 0; s < 6; ++s) {
        for (int t = s + 1; t < 6; ++t) {
            if (s / 2 == t / 2) {
                continue;
            }
            const bool mounted = s == skip || t == skip;
            const int fa = mounted ? mount : id[static_cast<std::size_t>(s)];
            const int fb = id[static_cast<std::size_t>(s == skip ? t : (t == skip ? s : t))];
            if (fa == 0 || fb == 0) {
                continue;
            }
            sc.set_adjacent(fa, fb);
            // the edge shared by sides s and t runs along the third axis
            const int ax = 3 - s / 2 - t / 2;
            V3 a = lo;
            a[static_cast<std::size_t>(s / 2)] = (s % 2) ? at(hi, s / 2) : at(lo, s / 2);
            a[static_cast<std::size_t>(t / 2)] = (t % 2) ? at(hi, t / 2) : at(lo, t / 2);
            V3 b = a;
            b[static_cast<std::size_t>(ax)] = at(hi, ax);
            edges.push_back({pl.point(a), pl.point(b), fa, fb, mounted ? kLower : kUpper,
                             name + side_name[s] + side_name[t]});
        }
    }
    return id;
}

void build_sphere(SceneScan& out, std::vector<SceneEdge>&, const Placement& pl) {
    out.scene.add_sphere("sphere", pl.point({out.spec.distance, 0, 0}), 50.0);
}

// Ground, step and box (local frame, D = distance, the scanner 1500 above the ground): near
// ground z = -1500 for x in [D - 2500, D + 1000], a riser at x = D + 1000 up 200 to the far
// ground z = -1300 up to x = D + 5000, y in [-1500, 1500]; a 600 mm cube standing on the near
// ground, centred at x = D, y = 0, turned 30 degrees about the vertical.
void build_plane_box(SceneScan& out, std::vector<SceneEdge>& edges, const Placement& pl) {
    RayScene& sc = out.scene;
    const double d = out.spec.distance;
    const V3 up{0, 0, 1};
    const int near = sc.add_rect("ground-near", pl.point({d - 2500, -1500, -1500}),
                                 pl.dir({3500, 0, 0}), pl.dir({0, 3000, 0}), pl.dir(up));
    const int riser = sc.add_rect("riser", pl.point({d + 1000, -1500, -1500}), pl.dir({0, 3000, 0}),
                                  pl.dir({0, 0, 200}), pl.dir({-1, 0, 0}));
    const int far = sc.add_rect("ground-far", pl.point({d + 1000, -1500, -1300}),
                                pl.dir({4000, 0, 0}), pl.dir({0, 3000, 0}), pl.dir(up));
    sc.set_adjacent(near, riser);
    sc.set_adjacent(far, riser);
    auto edge = [&](V3 a, V3 b, int f, int g, int kind, const char* label) {
        edges.push_back({pl.point(a), pl.point(b), f, g, kind, label});
    };
    const double x0 = d - 2500, x1 = d + 1000, x2 = d + 5000;
    edge({x0, -1500, -1500}, {x0, 1500, -1500}, near, 0, kBoundary, "ground-near-front");
    edge({x0, -1500, -1500}, {x1, -1500, -1500}, near, 0, kBoundary, "ground-near-right");
    edge({x0, 1500, -1500}, {x1, 1500, -1500}, near, 0, kBoundary, "ground-near-left");
    edge({x1, -1500, -1500}, {x1, -1500, -1300}, riser, 0, kBoundary, "riser-right");
    edge({x1, 1500, -1500}, {x1, 1500, -1300}, riser, 0, kBoundary, "riser-left");
    edge({x1, -1500, -1300}, {x2, -1500, -1300}, far, 0, kBoundary, "ground-far-right");
    edge({x1, 1500, -1300}, {x2, 1500, -1300}, far, 0, kBoundary, "ground-far-left");
    edge({x2, -1500, -1300}, {x2, 1500, -1300}, far, 0, kBoundary, "ground-far-back");
    edge({x1, -1500, -1500}, {x1, 1500, -1500}, near, riser, kLower, "step-foot");
    edge({x1, -1500, -1300}, {x1, 1500, -1300}, far, riser, kUpper, "step-edge");
    const double c = std::cos(deg(30)), s = std::sin(deg(30));
    const Placement box{pl.point({d, 0, -1200}), pl.dir({c, s, 0}), pl.dir({-s, c, 0}), pl.dir(up)};
    add_box(sc, edges, box, {-300, -300, -300}, {300, 300, 300}, 4, near, "box");
}

// The range scene, world frame: box [0,80] x [0,60] x [0,30] and a blob of two spheres.
void build_range_blob(SceneScan& out, std::vector<SceneEdge>& edges, const Placement& pl) {
    add_box(out.scene, edges, pl, {0, 0, 0}, {80, 60, 30}, -1, 0, "box");
    const int body = out.scene.add_sphere("blob-body", {38, 28, 52}, 16);
    const int head = out.scene.add_sphere("blob-head", {54, 42, 60}, 9);
    out.scene.set_adjacent(body, head);
}

// ---- the scanner ----------------------------------------------------------------------------

struct Ray {
    V3 o, d;
};

// The beam grid: sweep k (azimuth, or row offset along w), beam j along the sweep (elevation,
// or position along u); coordinates in rad (tls) or mm (range).
class Scanner {
public:
    Scanner(const SceneScan& s, bool spherical) : spherical_(spherical) {
        o_ = s.origin;
        f_ = s.forward;
        l_ = s.left;
        u_ = s.up;
    }
    // (along, across) coordinates of a world point: (elevation, azimuth) or (u, w).
    std::array<double, 2> coords(const V3& p) const {
        const V3 q = v_sub(p, o_);
        if (!spherical_) {
            return {v_dot(q, l_), v_dot(q, u_)};
        }
        const double x = v_dot(q, f_), y = v_dot(q, l_), z = v_dot(q, u_);
        return {std::atan2(z, std::hypot(x, y)), std::atan2(y, x)};
    }
    Ray ray(double along, double across) const {
        if (!spherical_) {
            return {v_add(o_, v_add(v_mul(l_, along), v_mul(u_, across))), f_};
        }
        const double c = std::cos(along);
        const V3 d = v_add(v_mul(f_, c * std::cos(across)),
                           v_add(v_mul(l_, c * std::sin(across)), v_mul(u_, std::sin(along))));
        return {o_, d};
    }
    bool spherical() const { return spherical_; }

private:
    bool spherical_;
    V3 o_{}, f_{}, l_{}, u_{};
};

struct Grid {
    double along0 = 0, across0 = 0, step = 0;
    std::size_t n_along = 0, n_across = 0;
};

struct Bounds {
    double a0 = 1e300, a1 = -1e300, c0 = 1e300, c1 = -1e300;
    void add(const std::array<double, 2>& ac) {
        a0 = std::min(a0, ac[0]);
        a1 = std::max(a1, ac[0]);
        c0 = std::min(c0, ac[1]);
        c1 = std::max(c1, ac[1]);
    }
};

// The scene's extent in scanner coordinates: rectangle borders and sphere contours, sampled.
Bounds scene_bounds(const SceneScan& s, const Scanner& sc) {
    Bounds b;
    for (const Face& f : s.scene.faces()) {
        if (f.kind == FaceKind::Sphere) {
            for (const auto& p : contour_circle(f, sc.spherical(), s.origin, s.forward, 256)) {
                b.add(sc.coords(p));
            }
            continue;
        }
        for (int i = 0; i <= 64; ++i) {
            const double w = i / 64.0;
            b.add(sc.coords(v_add(f.p, v_mul(f.a, w))));
            b.add(sc.coords(v_add(f.p, v_mul(f.b, w))));
            b.add(sc.coords(v_add(v_add(f.p, f.a), v_mul(f.b, w))));
            b.add(sc.coords(v_add(v_add(f.p, f.b), v_mul(f.a, w))));
        }
    }
    return b;
}

// The step that gives about target_points returns: the hit fraction of a probe grid over the
// scene's extent times the extent's area, over the target.
double derive_step(const SceneScan& s, const Scanner& sc, const Bounds& b) {
    std::size_t hits = 0;
    for (int i = 0; i < kProbe; ++i) {
        for (int j = 0; j < kProbe; ++j) {
            const Ray r = sc.ray(b.a0 + (b.a1 - b.a0) * (i + 0.5) / kProbe,
                                 b.c0 + (b.c1 - b.c0) * (j + 0.5) / kProbe);
            hits += s.scene.cast(r.o, r.d).hit() ? 1 : 0;
        }
    }
    const double area = (b.a1 - b.a0) * (b.c1 - b.c0) * static_cast<double>(hits) /
                        static_cast<double>(kProbe * kProbe);
    if (!(area > 0)) {
        throw UsageError("scene: the scanner sees nothing of the scene");
    }
    return std::sqrt(area / static_cast<double>(s.spec.target_points));
}

Grid make_grid(const Bounds& b, double step) {
    Grid g;
    g.step = step;
    const double margin = 2 * step;
    g.along0 = b.a0 - margin;
    g.across0 = b.c0 - margin;
    const double na = std::floor((b.a1 - b.a0 + 2 * margin) / step) + 1;
    const double nc = std::floor((b.c1 - b.c0 + 2 * margin) / step) + 1;
    if (na * nc > kMaxBeams) {
        throw UsageError("scene: step too fine (more than 5e7 beams)");
    }
    g.n_along = static_cast<std::size_t>(na);
    g.n_across = static_cast<std::size_t>(nc);
    return g;
}

// ---- returns --------------------------------------------------------------------------------

// Lateral spacing per unit of step at range t: t for angular steps, 1 for a grid.
double lateral(const Scanner& sc, double t) {
    return sc.spherical() ? t : 1.0;
}

// Two hits are on one continuous surface: the same face, or adjacent faces with the points
// less than `reach` apart — a crease crossed between them, not a jump to a far part of a face
// that only touches the first one elsewhere (the ground behind a box standing on it).
bool joined(const RayScene& scene, int fa, const V3& pa, int fb, const V3& pb, double reach) {
    return fa == fb || (scene.continuous(fa, fb) && v_norm(v_sub(pa, pb)) <= reach);
}

struct Return {
    V3 o, d;             // the beam
    double t = 0;        // noise-free range along it
    int surface = 0;     // face id; 0 = mixed pixel
    std::size_t seq = 0; // position of the beam in its sweep's acquisition order
};

// One beam: the central ray and four sub-rays at +-half the beam width along and across.
// All on one continuous surface: the central hit. Straddling a depth jump (a sub-ray on a face
// not continuous with the nearest hit) or an outline with the centre off the scene and at
// least two sub-rays on it (an edge pixel): a mixed pixel with probability `mixed` at the mean
// range of the sub-rays that hit, on the central ray; otherwise the central hit, if any.
bool beam_return(const SceneScan& s, const Scanner& sc, double along, double across, double u_mixed,
                 Return& out) {
    const double h = 0.5 * s.spec.beam_width * s.spec.step;
    const double off[5][2] = {{0, 0}, {h, 0}, {-h, 0}, {0, h}, {0, -h}};
    Hit hits[5];
    int nearest = -1, n_hit = 0;
    for (int i = 0; i < 5; ++i) {
        const Ray r = sc.ray(along + off[i][0], across + off[i][1]);
        hits[i] = s.scene.cast(r.o, r.d);
        if (hits[i].hit()) {
            ++n_hit;
            if (nearest < 0 || hits[i].t < hits[nearest].t) {
                nearest = i;
            }
        }
    }
    if (n_hit == 0) {
        return false;
    }
    const Ray c = sc.ray(along, across);
    const Ray rn = sc.ray(along + off[nearest][0], across + off[nearest][1]);
    const V3 pn = v_add(rn.o, v_mul(rn.d, hits[nearest].t));
    const double reach =
        kJoinReach * s.spec.beam_width * s.spec.step * lateral(sc, hits[nearest].t);
    bool jump = false;
    double sum = 0;
    for (int i = 0; i < 5; ++i) {
        if (hits[i].hit()) {
            const Ray r = sc.ray(along + off[i][0], across + off[i][1]);
            const V3 p = v_add(r.o, v_mul(r.d, hits[i].t));
            jump = jump || !joined(s.scene, hits[i].face, p, hits[nearest].face, pn, reach);
            sum += hits[i].t;
        }
    }
    out.o = c.o;
    out.d = c.d;
    const bool edge = !hits[0].hit() && n_hit >= 2;
    if ((jump || edge) && u_mixed < s.spec.mixed) {
        out.t = sum / n_hit;
        out.surface = 0;
        return true;
    }
    if (!hits[0].hit()) {
        return false;
    }
    out.t = hits[0].t;
    out.surface = hits[0].face;
    return true;
}

// The returns of sweep k, in acquisition order; two uniforms per beam (dropout, mixed).
std::vector<Return> sweep_returns(const SceneScan& s, const Scanner& sc, const Grid& g,
                                  std::size_t k, Rng& beam_rng) {
    std::vector<Return> out;
    const bool down = s.spec.order == SweepOrder::Serpentine && k % 2 == 1;
    const double across = g.across0 + static_cast<double>(k) * g.step;
    for (std::size_t i = 0; i < g.n_along; ++i) {
        const std::size_t j = down ? g.n_along - 1 - i : i;
        const double u_drop = beam_rng.uniform01();
        const double u_mixed = beam_rng.uniform01();
        Return r;
        if (u_drop < s.spec.dropout ||
            !beam_return(s, sc, g.along0 + static_cast<double>(j) * g.step, across, u_mixed, r)) {
            continue;
        }
        r.seq = i;
        out.push_back(r);
    }
    return out;
}

// Append a sweep's returns (>= 2) as path `path`, with segments and range noise.
void emit_sweep(SceneScan& s, const Scanner& sc, const std::vector<Return>& rs, std::uint32_t path,
                std::uint32_t& segment, Rng& noise_rng) {
    for (std::size_t i = 0; i < rs.size(); ++i) {
        const Return& r = rs[i];
        if (!s.points.empty()) {
            const bool start = i == 0;
            const Return& q = start ? r : rs[i - 1];
            const double reach = kJoinReach * s.spec.step * lateral(sc, r.t);
            const bool cut = !start && (r.seq != q.seq + 1 || r.surface == 0 || q.surface == 0 ||
                                        !joined(s.scene, r.surface, v_add(r.o, v_mul(r.d, r.t)),
                                                q.surface, v_add(q.o, v_mul(q.d, q.t)), reach));
            segment += (start || cut) ? 1 : 0;
        }
        const double t = r.t + s.spec.noise_range * noise_rng.gaussian();
        s.points.push_back(v_add(r.o, v_mul(r.d, t)));
        s.path_id.push_back(path);
        s.segment_id.push_back(segment);
        s.inf.push_back(r.surface == 0 ? 1 : 0);
        s.surface.push_back(static_cast<std::uint16_t>(r.surface));
    }
}

void check_scene_spec(const SceneSpec& sp) {
    auto prob = [](double v, const char* what) {
        if (!(v >= 0 && v <= 1)) {
            throw UsageError(std::string("scene: ") + what + " must be in [0, 1]");
        }
    };
    prob(sp.mixed, "mixed");
    prob(sp.dropout, "dropout");
    if (!(sp.noise_range >= 0) || !std::isfinite(sp.noise_range)) {
        throw UsageError("scene: noise_range must be finite and >= 0");
    }
    if (!(sp.beam_width > 0) || !std::isfinite(sp.beam_width)) {
        throw UsageError("scene: beam_width must be finite and > 0");
    }
    if (!(sp.distance >= 100 && sp.distance <= 1e6)) {
        throw UsageError("scene: distance must be in [100, 1e6] mm");
    }
    if (!(v_norm(sp.view) > 0) || !std::isfinite(v_norm(sp.view))) {
        throw UsageError("scene: view direction must be finite and not zero");
    }
    if (!(sp.step >= 0) || !std::isfinite(sp.step) || (sp.step == 0 && sp.target_points < 100)) {
        throw UsageError("scene: step must be finite and >= 0; target_points >= 100");
    }
}

// The scanner frame: tls from position, yaw and pitch; range from the view direction, with u
// the row direction (perpendicular to the view, horizontal unless the view is near vertical)
// and the grid's origin plane 500 mm before the scene's centre.
Placement scanner_frame(const SceneSpec& sp) {
    Placement p;
    if (is_spherical(sp.scene)) {
        const double y = deg(sp.yaw_deg), t = deg(sp.pitch_deg);
        p.o = sp.position;
        p.f = {std::cos(t) * std::cos(y), std::cos(t) * std::sin(y), std::sin(t)};
        p.l = {-std::sin(y), std::cos(y), 0};
        p.u = {-std::sin(t) * std::cos(y), -std::sin(t) * std::sin(y), std::cos(t)};
        return p;
    }
    p.f = v_unit(sp.view);
    const V3 ref = std::abs(p.f[2]) < 0.9 ? V3{0, 0, 1} : V3{0, 1, 0};
    p.l = v_unit(v_cross(p.f, ref));
    p.u = v_cross(p.l, p.f);
    p.o = v_sub(V3{40, 30, 30}, v_mul(p.f, 500));
    return p;
}

} // namespace

std::size_t SceneScan::path_count() const {
    return path_id.empty() ? 0 : static_cast<std::size_t>(path_id.back()) + 1;
}

std::size_t SceneScan::segment_count() const {
    return segment_id.empty() ? 0 : static_cast<std::size_t>(segment_id.back()) + 1;
}

SceneScan generate_scene_scan(const SceneSpec& spec) {
    check_scene_spec(spec);
    SceneScan s;
    s.spec = spec;
    const bool spherical = is_spherical(spec.scene);
    const Placement pl = scanner_frame(spec);
    s.origin = pl.o;
    s.forward = pl.f;
    s.left = pl.l;
    s.up = pl.u;
    // tls scenes are built in the scanner's frame; the range scene is fixed in the world
    const Placement world = spherical ? pl : Placement{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    std::vector<SceneEdge> edges;
    switch (spec.scene) {
    case Scene::TlsSphere:
        build_sphere(s, edges, world);
        break;
    case Scene::TlsPlaneBox:
        build_plane_box(s, edges, world);
        break;
    case Scene::RangeBlob:
        build_range_blob(s, edges, world);
        break;
    }
    const Scanner sc(s, spherical);
    const Bounds b = scene_bounds(s, sc);
    s.spec.step = spec.step > 0 ? spec.step : derive_step(s, sc, b);
    s.spacing = spherical ? s.spec.step * spec.distance : s.spec.step;
    const Grid g = make_grid(b, s.spec.step);

    Rng beam_rng(splitmix64(spec.seed ^ kBeamStream));
    Rng noise_rng(splitmix64(spec.seed ^ kRangeStream));
    std::uint32_t path = 0, segment = 0;
    for (std::size_t k = 0; k < g.n_across; ++k) {
        const std::vector<Return> rs = sweep_returns(s, sc, g, k, beam_rng);
        if (rs.size() >= 2) {
            emit_sweep(s, sc, rs, path++, segment, noise_rng);
        }
    }
    const double curve_step = std::max(kSceneCurveStep, s.spacing / 4);
    const Viewer viewer{spherical, s.origin, s.forward};
    s.creases = visible_creases(s.scene, edges, viewer, curve_step);
    s.silhouette = visible_silhouette(s.scene, edges, viewer, curve_step);
    return s;
}

std::string_view to_string(Scene s) {
    switch (s) {
    case Scene::TlsSphere:
        return "tls-sphere";
    case Scene::TlsPlaneBox:
        return "tls-plane-box";
    case Scene::RangeBlob:
        return "range-blob";
    }
    return "?";
}

std::string_view to_string(SweepOrder o) {
    return o == SweepOrder::Serpentine ? "serpentine" : "raster";
}

Scene parse_scene(std::string_view name) {
    for (Scene s : {Scene::TlsSphere, Scene::TlsPlaneBox, Scene::RangeBlob}) {
        if (name == to_string(s)) {
            return s;
        }
    }
    throw UsageError("unknown scene '" + std::string(name) +
                     "' (tls-sphere|tls-plane-box|range-blob)");
}

SweepOrder parse_sweep_order(std::string_view name) {
    if (name == "raster") {
        return SweepOrder::Raster;
    }
    if (name == "serpentine") {
        return SweepOrder::Serpentine;
    }
    throw UsageError("unknown sweep order '" + std::string(name) + "' (raster|serpentine)");
}

bool is_spherical(Scene s) {
    return s != Scene::RangeBlob;
}

} // namespace scanpath::synth
