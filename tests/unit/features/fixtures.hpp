// fixtures.hpp: small test meshes for the features module — the constrained Delaunay
// triangulation of a few crossing-free paths, as path-triangulate would write it (CGAL's CDT,
// in tests only). Implemented in fixtures_test.cpp.
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <functional>
#include <vector>

namespace scanpath::testing {

// CDT of the paths' points with every path edge a constraint; edges tagged Path, or Inf when
// an end is an ∞-point. Faces ccw, canonical order; vertices in path order.
MeshData cdt_mesh(const std::vector<std::vector<PathPoint>>& paths);

// Raster paths parallel to x: rows y = y0 + r·dy (r < rows), points x = x0 + k·dx (≤ x1),
// plus, per row, the extra x positions extra(r) (sorted in); z = height(x, y).
std::vector<std::vector<PathPoint>>
raster_paths(int rows, double y0, double dy, double x0, double x1, double dx,
             const std::function<double(double, double)>& height,
             const std::function<std::vector<double>(int)>& extra = {});

} // namespace scanpath::testing
