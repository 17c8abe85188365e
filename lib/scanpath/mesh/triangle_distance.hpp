// triangle_distance.hpp: exact closest point on a triangle to a query point.
//
// Input:   p query point; a, b, c triangle corners (may be degenerate: a segment or a point)
// Output:  the point of the closed triangle nearest to p; its squared distance via dist2.
// Method:  Voronoi-region classification of p against the triangle's vertices, edges and face
//          (barycentric coordinates from dot products), as in Ericson, Real-Time Collision
//          Detection (2005) §5.1.5. Degenerate triangles fall into vertex/edge regions.
// Cost:    O(1), no allocation. Determinism: pure function of the inputs.
#pragma once

#include "scanpath/mesh/vec3.hpp"

namespace scanpath::mesh {

V3 closest_point_on_triangle(V3 p, V3 a, V3 b, V3 c);

inline double point_triangle_dist2(V3 p, V3 a, V3 b, V3 c) {
    const V3 d = p - closest_point_on_triangle(p, a, b, c);
    return dot(d, d);
}

} // namespace scanpath::mesh
