// mesh_test_util.hpp: small meshes for the mesh and plot tests.
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <cmath>
#include <functional>

namespace scanpath::testing {

// (n+1) x (n+1) grid over [0, size]², two ccw triangles per cell, z = f(x, y).
inline MeshData grid_mesh(int n, double size, const std::function<double(double, double)>& f) {
    MeshData m;
    m.header.kind = "mesh";
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            PathPoint p;
            p.x = size * i / n;
            p.y = size * j / n;
            p.z = f(p.x, p.y);
            m.vertices.push_back(p);
        }
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return m;
}

// A fan around vertex 0 at `centre` with ring vertices ring[k] (ccw), closed.
inline MeshData fan_mesh(const std::array<double, 3>& centre,
                         const std::vector<std::array<double, 3>>& ring) {
    MeshData m;
    PathPoint c;
    c.x = centre[0];
    c.y = centre[1];
    c.z = centre[2];
    m.vertices.push_back(c);
    for (const auto& r : ring) {
        PathPoint p;
        p.x = r[0];
        p.y = r[1];
        p.z = r[2];
        m.vertices.push_back(p);
    }
    const auto k = static_cast<std::uint32_t>(ring.size());
    for (std::uint32_t i = 0; i < k; ++i)
        m.faces.push_back({0, 1 + i, 1 + (i + 1) % k});
    return m;
}

} // namespace scanpath::testing
