// scene.cpp: ray casting against spheres and rectangles (scene.hpp).
#include "scanpath/synth/scene.hpp"

#include "scanpath/core/errors.hpp"

#include <algorithm>

namespace scanpath::synth {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ray parameter where o + t d crosses the rectangle, inf when it does not (or is parallel).
double ray_rect(const V3& o, const V3& d, const Face& f) {
    const V3 n = v_cross(f.a, f.b);
    const double denom = v_dot(d, n);
    if (denom == 0) {
        return kInf;
    }
    const double t = v_dot(v_sub(f.p, o), n) / denom;
    if (!(t > 0)) {
        return kInf;
    }
    const V3 q = v_sub(v_add(o, v_mul(d, t)), f.p);
    const double u = v_dot(q, f.a) / v_dot(f.a, f.a);
    const double v = v_dot(q, f.b) / v_dot(f.b, f.b);
    return (u >= 0 && u <= 1 && v >= 0 && v <= 1) ? t : kInf;
}

double rect_distance(const V3& q, const Face& f) {
    const V3 w = v_sub(q, f.p);
    const double u = std::clamp(v_dot(w, f.a) / v_dot(f.a, f.a), 0.0, 1.0);
    const double v = std::clamp(v_dot(w, f.b) / v_dot(f.b, f.b), 0.0, 1.0);
    return v_norm(v_sub(w, v_add(v_mul(f.a, u), v_mul(f.b, v))));
}

} // namespace

double ray_sphere_entry(const V3& o, const V3& d, const V3& c, double r) {
    const V3 oc = v_sub(o, c);
    const double b = v_dot(oc, d);
    // r^2 minus the squared distance of the centre from the line: no cancellation of the two
    // large terms b^2 and |oc|^2 when the sphere is small and far away.
    const V3 perp = v_sub(oc, v_mul(d, b));
    const double disc = r * r - v_dot(perp, perp);
    if (disc < 0 || v_dot(oc, oc) <= r * r) {
        return kInf;
    }
    const double t = -b - std::sqrt(disc);
    return t > 0 ? t : kInf;
}

int RayScene::add_sphere(std::string label, const V3& c, double r) {
    if (!(r > 0)) {
        throw UsageError("scene: sphere radius must be > 0");
    }
    Face f;
    f.kind = FaceKind::Sphere;
    f.id = static_cast<int>(faces_.size()) + 1;
    f.label = std::move(label);
    f.c = c;
    f.r = r;
    faces_.push_back(f);
    return f.id;
}

int RayScene::add_rect(std::string label, const V3& p, const V3& a, const V3& b, const V3& n) {
    Face f;
    f.kind = FaceKind::Rect;
    f.id = static_cast<int>(faces_.size()) + 1;
    f.label = std::move(label);
    f.p = p;
    f.a = a;
    f.b = b;
    f.n = v_unit(n);
    faces_.push_back(f);
    return f.id;
}

void RayScene::set_adjacent(int f, int g) {
    adjacent_.emplace_back(std::min(f, g), std::max(f, g));
}

Hit RayScene::cast(const V3& o, const V3& d) const {
    Hit h;
    for (const Face& f : faces_) {
        const double t =
            f.kind == FaceKind::Sphere ? ray_sphere_entry(o, d, f.c, f.r) : ray_rect(o, d, f);
        if (t < h.t) { // ties keep the face added first
            h.t = t;
            h.face = f.id;
        }
    }
    return h;
}

bool RayScene::continuous(int f, int g) const {
    if (f == g) {
        return true;
    }
    const std::pair<int, int> key{std::min(f, g), std::max(f, g)};
    return std::find(adjacent_.begin(), adjacent_.end(), key) != adjacent_.end();
}

double RayScene::distance(const V3& q) const {
    double best = kInf;
    for (const Face& f : faces_) {
        const double dd = f.kind == FaceKind::Sphere ? std::abs(v_norm(v_sub(q, f.c)) - f.r)
                                                     : rect_distance(q, f);
        best = std::min(best, dd);
    }
    return best;
}

V3 RayScene::normal(int id, const V3& q) const {
    const Face& f = face(id);
    return f.kind == FaceKind::Sphere ? v_unit(v_sub(q, f.c)) : f.n;
}

} // namespace scanpath::synth
