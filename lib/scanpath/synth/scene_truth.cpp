// scene_truth.cpp: visible creases and silhouettes of a scene (scene_truth.hpp).
#include "scanpath/synth/scene_truth.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::synth {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

using Pts = std::vector<V3>;

// Points from a to b, at most `step` apart, both ends included.
Pts sample_segment(const V3& a, const V3& b, double step) {
    const double len = v_norm(v_sub(b, a));
    const auto n = static_cast<std::size_t>(std::ceil(len / step));
    Pts out;
    out.reserve(n + 1);
    for (std::size_t i = 0; i <= n; ++i) {
        const double w = n == 0 ? 0.0 : static_cast<double>(i) / static_cast<double>(n);
        out.push_back(v_add(a, v_mul(v_sub(b, a), w)));
    }
    return out;
}

// Circle about centre c with radius r in the plane perpendicular to unit axis `ax`.
Pts circle(const V3& c, const V3& ax, double r, std::size_t n) {
    const V3 ref = std::abs(ax[2]) < 0.9 ? V3{0, 0, 1} : V3{1, 0, 0};
    const V3 e1 = v_unit(v_cross(ax, ref));
    const V3 e2 = v_cross(ax, e1);
    Pts out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double a = kTwoPi * static_cast<double>(i) / static_cast<double>(n);
        out.push_back(v_add(c, v_add(v_mul(e1, r * std::cos(a)), v_mul(e2, r * std::sin(a)))));
    }
    return out;
}

std::size_t count_for(double length, double step) {
    return std::max<std::size_t>(8, static_cast<std::size_t>(std::ceil(length / step)));
}

// Maximal runs of flagged points (>= 2 points) as curves; a closed loop whose points are all
// flagged is one closed curve, and a run across the loop's seam is joined.
void add_runs(const Pts& pts, const std::vector<char>& on, bool closed, int kind,
              const std::string& label, std::vector<Curve>& out) {
    const std::size_t n = pts.size();
    if (closed && std::all_of(on.begin(), on.end(), [](char c) { return c != 0; })) {
        out.push_back({kind, true, pts, label});
        return;
    }
    std::size_t start = 0;
    if (closed) { // begin after an unflagged point so no run crosses the seam
        while (on[start]) {
            ++start;
        }
    }
    Curve cur{kind, false, {}, label};
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = (start + k) % n;
        if (on[i]) {
            cur.pts.push_back(pts[i]);
            continue;
        }
        if (cur.pts.size() >= 2) {
            out.push_back(cur);
        }
        cur.pts.clear();
    }
    if (cur.pts.size() >= 2) {
        out.push_back(cur);
    }
}

bool inside_other_sphere(const RayScene& scene, const Face& f, const V3& p) {
    for (const Face& g : scene.faces()) {
        if (g.kind == FaceKind::Sphere && g.id != f.id &&
            v_norm(v_sub(p, g.c)) < g.r * (1 - 1e-12)) {
            return true;
        }
    }
    return false;
}

// Where the beams grazing a contour land behind it: runs of hits.
void add_shadow(const RayScene& scene, const Viewer& viewer, const Curve& contour,
                std::vector<Curve>& out) {
    Pts pts;
    std::vector<char> on;
    for (const V3& p : contour.pts) {
        V3 o, d;
        double t = 0;
        viewer.beam_to(p, o, d, t);
        const V3 beyond = v_add(p, v_mul(d, 1e-6 * std::abs(t) + 1e-3));
        const Hit h = scene.cast(beyond, d);
        pts.push_back(h.hit() ? v_add(beyond, v_mul(d, h.t)) : p);
        on.push_back(h.hit() ? 1 : 0);
    }
    add_runs(pts, on, contour.closed, kBoundary, contour.label + "-shadow", out);
}

} // namespace

void Viewer::beam_to(const V3& p, V3& o, V3& d, double& t) const {
    if (spherical) {
        const V3 q = v_sub(p, origin);
        t = v_norm(q);
        o = origin;
        d = v_mul(q, 1.0 / t);
        return;
    }
    d = v_unit(view);
    t = v_dot(v_sub(p, origin), d);
    o = v_sub(p, v_mul(d, t));
}

bool Viewer::sees(const RayScene& scene, const V3& p) const {
    V3 o, d;
    double t = 0;
    beam_to(p, o, d, t);
    return scene.cast(o, d).t >= t - (1e-6 * std::abs(t) + 1e-6);
}

bool Viewer::faces(const RayScene& scene, int id, const V3& p) const {
    V3 o, d;
    double t = 0;
    beam_to(p, o, d, t);
    return v_dot(scene.normal(id, p), d) < 0;
}

std::vector<V3> contour_circle(const Face& f, bool spherical, const V3& origin, const V3& view,
                               std::size_t n) {
    if (!spherical) {
        return circle(f.c, v_unit(view), f.r, n);
    }
    const V3 oc = v_sub(f.c, origin);
    const double dist = v_norm(oc);
    const V3 ax = v_mul(oc, 1.0 / dist);
    const V3 c = v_sub(f.c, v_mul(ax, f.r * f.r / dist));
    return circle(c, ax, f.r * std::sqrt(dist * dist - f.r * f.r) / dist, n);
}

std::vector<Curve> visible_creases(const RayScene& scene, const std::vector<SceneEdge>& edges,
                                   const Viewer& viewer, double step) {
    std::vector<Curve> out;
    for (const SceneEdge& e : edges) {
        if (e.g == 0) {
            continue;
        }
        const Pts pts = sample_segment(e.a, e.b, step);
        std::vector<char> on;
        for (const V3& p : pts) {
            on.push_back(viewer.sees(scene, p) && viewer.faces(scene, e.f, p) &&
                         viewer.faces(scene, e.g, p));
        }
        add_runs(pts, on, false, e.kind, e.label, out);
    }
    for (const auto& [fa, fb] : scene.adjacency()) { // where two spheres of the union meet
        const Face& a = scene.face(fa);
        const Face& b = scene.face(fb);
        if (a.kind != FaceKind::Sphere || b.kind != FaceKind::Sphere) {
            continue;
        }
        const V3 ab = v_sub(b.c, a.c);
        const double d = v_norm(ab);
        const double x = (d * d + a.r * a.r - b.r * b.r) / (2 * d);
        const double r = std::sqrt(std::max(0.0, a.r * a.r - x * x));
        const V3 ax = v_mul(ab, 1.0 / d);
        const Pts pts = circle(v_add(a.c, v_mul(ax, x)), ax, r, count_for(kTwoPi * r, step));
        std::vector<char> on;
        for (const V3& p : pts) {
            on.push_back(viewer.sees(scene, p));
        }
        add_runs(pts, on, true, kLower, a.label + "-" + b.label, out);
    }
    return out;
}

std::vector<Curve> visible_silhouette(const RayScene& scene, const std::vector<SceneEdge>& edges,
                                      const Viewer& viewer, double step) {
    std::vector<Curve> contours;
    for (const SceneEdge& e : edges) {
        if (e.g != 0 && e.kind != kUpper) {
            continue;
        }
        const Pts pts = sample_segment(e.a, e.b, step);
        std::vector<char> on;
        for (const V3& p : pts) {
            const bool ff = viewer.faces(scene, e.f, p);
            const bool rim = e.g == 0 ? ff : ff != viewer.faces(scene, e.g, p);
            on.push_back(rim && viewer.sees(scene, p));
        }
        add_runs(pts, on, false, kBoundary, e.label, contours);
    }
    for (const Face& f : scene.faces()) {
        if (f.kind != FaceKind::Sphere) {
            continue;
        }
        const Pts pts = contour_circle(f, viewer.spherical, viewer.origin, viewer.view,
                                       count_for(kTwoPi * f.r, step));
        std::vector<char> on;
        for (const V3& p : pts) {
            on.push_back(!inside_other_sphere(scene, f, p) && viewer.sees(scene, p));
        }
        add_runs(pts, on, true, kBoundary, f.label + "-contour", contours);
    }
    std::vector<Curve> out = contours;
    for (const Curve& c : contours) {
        add_shadow(scene, viewer, c, out);
    }
    return out;
}

} // namespace scanpath::synth
