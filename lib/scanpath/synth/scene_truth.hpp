// scene_truth.hpp: what a scanner sees of an analytic scene (scene.hpp) — the visible crease
// lines and the silhouette (outline in the scanner's view), as truth curves for tls.hpp.
//
// Internal to scanpath::synth (generate_scene_scan and the tests use it).
//   crease      a scene edge between two continuous faces, both facing the scanner, not
//               hidden; kind upper (convex) or lower (concave); also where two spheres of a
//               union meet (lower)
//   silhouette  kind boundary, three labels:
//               <edge> / <sphere>-contour  the occluding contour: a convex edge between a face
//                   that faces the scanner and one that does not, a sphere's rim as seen, or
//                   an outline edge of the scene (a face's free border), where visible
//               <...>-shadow  where the beams grazing that contour land behind it (the far
//                   side of the occlusion gap); absent where nothing is behind
// Visibility: the first hit along the beam through the point is not closer than the point
// (up to 1e-6 relative + 1e-6 mm). Curves are open runs of visible samples at most `step`
// apart (3D), closed when a whole loop is visible.
#pragma once

#include "scanpath/synth/scene.hpp"
#include "scanpath/synth/synth.hpp"

#include <string>
#include <vector>

namespace scanpath::synth {

// Smallest vertex spacing of the scene truth curves (mm); the curves use
// max(kSceneCurveStep, spacing / 4).
inline constexpr double kSceneCurveStep = 0.5;

struct SceneEdge {
    V3 a{}, b{};       // end points, world
    int f = 0, g = 0;  // the two faces (ids); g = 0: an outline edge of face f
    int kind = 0;      // kUpper convex, kLower concave, kBoundary (outline edges)
    std::string label; // no spaces
};

// How the scanner looks: from `origin` (spherical) or along `view` (parallel beams).
struct Viewer {
    bool spherical = true;
    V3 origin{}, view{};
    // The beam through p: origin and unit direction; t = the range of p along it.
    void beam_to(const V3& p, V3& o, V3& d, double& t) const;
    // p is hit first by its beam (nothing of the scene lies in front of it).
    bool sees(const RayScene& scene, const V3& p) const;
    // face `id` at p faces the scanner (outward normal against the beam).
    bool faces(const RayScene& scene, int id, const V3& p) const;
};

// contour_circle: n points of a sphere's rim as the scanner sees it — the circle of tangency
// of the beams from `origin` (spherical) or of beams parallel to `view`.
// Pre: f is a sphere; origin outside it; n >= 3
std::vector<V3> contour_circle(const Face& f, bool spherical, const V3& origin, const V3& view,
                               std::size_t n);

// visible_creases / visible_silhouette: the truth curves described above, in scene order
// (edges in the given order, then spheres). Cost: O(curve samples · faces).
std::vector<Curve> visible_creases(const RayScene& scene, const std::vector<SceneEdge>& edges,
                                   const Viewer& viewer, double step);
std::vector<Curve> visible_silhouette(const RayScene& scene, const std::vector<SceneEdge>& edges,
                                      const Viewer& viewer, double step);

} // namespace scanpath::synth
