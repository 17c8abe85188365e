// scene.hpp: analytic scenes for the ray-cast scanner models (tls.hpp): spheres and planar
// rectangles with face ids and outward normals, first-hit ray casting, face adjacency.
//
// A scene is what a range scanner sees: every face is a surface piece with an id (1, 2, ...;
// 0 means "no face"); two faces are adjacent when they share an edge (or a crease curve), so
// a beam that lands on both sees one continuous surface, while a beam that lands on two
// faces that are not adjacent straddles a depth jump (a silhouette or an occlusion).
// Spheres form a union (the first entry into any sphere is the first hit), which is how the
// blob of the range scene is made of two overlapping spheres.
//
// Units: mm. Determinism: plain IEEE arithmetic and std::sqrt only.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace scanpath::synth {

using V3 = std::array<double, 3>;

inline V3 v_add(const V3& a, const V3& b) {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline V3 v_sub(const V3& a, const V3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline V3 v_mul(const V3& a, double s) {
    return {a[0] * s, a[1] * s, a[2] * s};
}
inline double v_dot(const V3& a, const V3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline V3 v_cross(const V3& a, const V3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double v_norm(const V3& a) {
    return std::sqrt(v_dot(a, a));
}
inline V3 v_unit(const V3& a) {
    return v_mul(a, 1.0 / v_norm(a));
}

enum class FaceKind { Sphere, Rect };

struct Face {
    FaceKind kind = FaceKind::Rect;
    int id = 0;        // 1, 2, ... in the order added
    std::string label; // e.g. "sphere", "box-front"; written to the .scene file
    V3 c{};            // Sphere: centre
    double r = 0;      // Sphere: radius (> 0)
    V3 p{}, a{}, b{};  // Rect: the points p + u a + v b, u, v in [0, 1]; a ⟂ b
    V3 n{};            // Rect: unit outward normal (the side the surface is seen from)
};

struct Hit {
    double t = std::numeric_limits<double>::infinity(); // ray parameter (range for a unit ray)
    int face = 0;                                       // face id; 0 = no hit
    bool hit() const { return face != 0; }
};

class RayScene {
public:
    // Add a sphere (centre c, radius r > 0) or a rectangle (corner p, perpendicular edge
    // vectors a and b, outward normal n, unit); returns the new face's id.
    int add_sphere(std::string label, const V3& c, double r);
    int add_rect(std::string label, const V3& p, const V3& a, const V3& b, const V3& n);
    // Mark faces f and g (ids) adjacent: they share an edge or a crease curve.
    void set_adjacent(int f, int g);

    // cast: the first hit of the ray o + t d, t > 0.
    //
    // Input:   o origin, d direction (unit, so t is the range)
    // Output:  the smallest t > 0 at which the ray enters a sphere or crosses a rectangle
    //          (boundary included), and that face's id; face 0 and t = inf when it hits nothing
    // Pre:     o outside every sphere
    // Cost:    O(faces)
    Hit cast(const V3& o, const V3& d) const;

    // continuous: true when faces f and g (ids > 0) are the same or adjacent.
    bool continuous(int f, int g) const;
    // Distance from q to the nearest face (sphere: | |q - c| - r |; rectangle: to the closed
    // rectangle). Infinity for an empty scene.
    double distance(const V3& q) const;
    // Outward unit normal of face `id` at q (q on or near that face).
    V3 normal(int id, const V3& q) const;

    const std::vector<Face>& faces() const { return faces_; }
    const Face& face(int id) const { return faces_.at(static_cast<std::size_t>(id - 1)); }
    const std::vector<std::pair<int, int>>& adjacency() const { return adjacent_; }

private:
    std::vector<Face> faces_;
    std::vector<std::pair<int, int>> adjacent_; // (smaller id, larger id), in the order set
};

// Ray parameter of the entry into sphere (c, r) along o + t d (d unit); inf when the ray
// misses it or starts inside it. Exposed for the unit tests.
double ray_sphere_entry(const V3& o, const V3& d, const V3& c, double r);

} // namespace scanpath::synth
