// mesh_data.hpp: the mesh stream's in-memory form — vertices with their path flags, triangles,
// and tagged edges (path / ∞ / feature). Indices are 0-based into `vertices`.
#pragma once

#include "scanpath/core/types.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace scanpath {

enum class EdgeKind : std::uint8_t { Other = 0, Path = 1, Inf = 2, Feature = 3, Boundary = 4 };

struct MeshEdge {
    std::uint32_t a = 0, b = 0;
    EdgeKind kind = EdgeKind::Path;
};

struct MeshData {
    StreamHeader header; // kind "mesh"
    std::vector<PathPoint> vertices;
    std::vector<std::array<std::uint32_t, 3>> faces; // counter-clockwise seen from +z
    std::vector<MeshEdge> edges;
};

} // namespace scanpath
