// vec3.hpp: a minimal 3-vector for the mesh metrics (plain doubles, no expression templates, so
// results do not depend on vectorisation choices).
#pragma once

#include "scanpath/core/types.hpp"

#include <cmath>

namespace scanpath::mesh {

struct V3 {
    double x = 0, y = 0, z = 0;
};

inline V3 v3(const PathPoint& p) {
    return {p.x, p.y, p.z};
}
inline V3 operator+(V3 a, V3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V3 operator-(V3 a, V3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline V3 operator*(double s, V3 a) {
    return {s * a.x, s * a.y, s * a.z};
}
inline double dot(V3 a, V3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V3 cross(V3 a, V3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(V3 a) {
    return std::sqrt(dot(a, a));
}
// Angle between two vectors in [0, π], robust for nearly parallel vectors (atan2 form).
inline double angle_between(V3 a, V3 b) {
    return std::atan2(norm(cross(a, b)), dot(a, b));
}

} // namespace scanpath::mesh
