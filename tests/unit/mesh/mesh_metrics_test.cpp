#include "scanpath/mesh/mesh_metrics.hpp"

#include <catch2/catch.hpp>

#include "mesh_test_util.hpp"

using namespace scanpath;
using namespace scanpath::mesh;

TEST_CASE("mesh_metrics: grid area, bbox and one boundary loop", "[mesh]") {
    const auto m = testing::grid_mesh(4, 2.0, [](double, double) { return 1.0; });
    CHECK(mesh_area(m) == Approx(4.0));
    const auto b = bounding_box(m);
    CHECK(b.lo.x == 0);
    CHECK(b.hi.y == 2);
    CHECK(b.lo.z == 1);
    const auto et = build_edge_table(m);
    CHECK(et.edges.size() == 16 + 16 + 8 + 16); // 40 axis edges + 16 diagonals
    const auto bl = boundary_loops(m, et);
    CHECK(bl.loops.size() == 1);
    CHECK(bl.open.empty());
    CHECK(bl.boundary_edges == 16);
    CHECK(bl.loop_length == Approx(8.0));
    const auto d = mesh_defects(m, et);
    CHECK(d.degenerate_faces == 0);
    CHECK(d.non_manifold_edges == 0);
    CHECK(d.non_manifold_vertices == 0);
    CHECK(d.inconsistent_edges == 0);
    CHECK(d.components == 1);
}

TEST_CASE("mesh_metrics: a hole makes a second loop", "[mesh]") {
    auto m = testing::grid_mesh(4, 4.0, [](double, double) { return 0.0; });
    // Remove the two triangles of cell (1, 1) and of cell (2, 1).
    std::vector<std::array<std::uint32_t, 3>> keep;
    for (std::size_t i = 0; i < m.faces.size(); ++i) {
        const std::size_t cell = i / 2;
        if (cell != 1 * 4 + 1 && cell != 1 * 4 + 2)
            keep.push_back(m.faces[i]);
    }
    m.faces = keep;
    const auto bl = boundary_loops(m, build_edge_table(m));
    REQUIRE(bl.loops.size() == 2);
    CHECK(bl.loop_length == Approx(16.0 + 6.0));
}

TEST_CASE("mesh_defects: non-manifold edge, duplicate, degenerate, bow-tie", "[mesh]") {
    MeshData m;
    auto add = [&](double x, double y, double z) {
        PathPoint p;
        p.x = x;
        p.y = y;
        p.z = z;
        m.vertices.push_back(p);
    };
    add(0, 0, 0);                               // 0
    add(1, 0, 0);                               // 1
    add(0, 1, 0);                               // 2
    add(0, -1, 0);                              // 3
    add(0, 0, 1);                               // 4
    add(2, 0, 0);                               // 5  collinear with 0, 1
    add(-1, -1, 0);                             // 6
    add(-1, 1, 0);                              // 7
    add(9, 9, 9);                               // 8 isolated
    m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, // edge 0-1 has three faces
               {0, 1, 2},                       // duplicate
               {0, 1, 5},                       // zero area
               {3, 3, 1}};                      // repeated index
    auto et = build_edge_table(m);
    auto d = mesh_defects(m, et);
    CHECK(d.non_manifold_edges == 1);
    CHECK(d.duplicate_faces == 1);
    CHECK(d.degenerate_faces == 2);
    CHECK(d.repeated_index_faces == 1);
    CHECK(d.isolated_vertices == 3); // 6, 7, 8
    CHECK(d.non_manifold_vertices == 0);
}

TEST_CASE("mesh_defects: two triangles touching at a vertex (bow-tie)", "[mesh]") {
    MeshData m;
    for (auto [x, y] : {std::pair{0.0, 0.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, -1.0}, {-1.0, 1.0}}) {
        PathPoint p;
        p.x = x;
        p.y = y;
        m.vertices.push_back(p);
    }
    m.faces = {{0, 1, 2}, {0, 4, 3}};
    const auto et = build_edge_table(m);
    const auto d = mesh_defects(m, et);
    CHECK(d.non_manifold_vertices == 1);
    CHECK(d.components == 2);
    const auto bl = boundary_loops(m, et);
    CHECK(bl.loops.size() + bl.open.size() >= 2);
}
