#include "scanpath/mesh/aabb_tree.hpp"

#include <catch2/catch.hpp>

#include <random>

#include "mesh_test_util.hpp"

using namespace scanpath;
using namespace scanpath::mesh;

namespace {
double unit01(std::mt19937_64& g) {
    return static_cast<double>(g() >> 11) * 0x1.0p-53;
}
} // namespace

TEST_CASE("TriangleTree: nearest equals brute force", "[mesh]") {
    const auto m = testing::grid_mesh(20, 10.0, [](double x, double y) {
        return std::sin(x) * std::cos(0.7 * y) + (x > 5 ? 1 : 0);
    });
    std::vector<V3> pts;
    for (const auto& v : m.vertices)
        pts.push_back(v3(v));
    TriangleTree tree(pts, m.faces);
    std::mt19937_64 g(42);
    for (int t = 0; t < 300; ++t) {
        const V3 q{unit01(g) * 14 - 2, unit01(g) * 14 - 2, unit01(g) * 6 - 3};
        double best = 1e300;
        for (const auto& f : m.faces)
            best = std::min(best, point_triangle_dist2(q, pts[f[0]], pts[f[1]], pts[f[2]]));
        const auto hit = tree.nearest(q);
        REQUIRE(hit.found());
        CHECK(hit.dist2 == best);
    }
}

TEST_CASE("TriangleTree: visit_xy finds the covering triangles", "[mesh]") {
    const auto m = testing::grid_mesh(8, 8.0, [](double, double) { return 0.0; });
    std::vector<V3> pts;
    for (const auto& v : m.vertices)
        pts.push_back(v3(v));
    TriangleTree tree(pts, m.faces);
    std::vector<std::uint32_t> hits;
    tree.visit_xy(3.25, 4.5, [&](std::uint32_t f) { hits.push_back(f); });
    // The two triangles of cell (3, 4) have boxes containing the point.
    std::sort(hits.begin(), hits.end());
    const std::uint32_t cell = 2 * (4 * 8 + 3);
    CHECK(std::find(hits.begin(), hits.end(), cell) != hits.end());
    CHECK(std::find(hits.begin(), hits.end(), cell + 1) != hits.end());
    CHECK(hits.size() == 2);
    hits.clear();
    tree.visit_xy(20, 20, [&](std::uint32_t f) { hits.push_back(f); });
    CHECK(hits.empty());
}

TEST_CASE("TriangleTree: empty and point sets", "[mesh]") {
    TriangleTree empty({}, {});
    CHECK_FALSE(empty.nearest({0, 0, 0}).found());
    TriangleTree points({{0, 0, 0}, {1, 0, 0}, {5, 5, 5}}, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
    const auto h = points.nearest({0.9, 0.1, 0});
    CHECK(h.face == 1);
    CHECK(h.dist2 == Approx(0.02));
}

TEST_CASE("TriangleTree::vertical_offset: the covering face of smallest |dz|", "[mesh]") {
    // two stacked triangles over the same x-y (a fold) and a vertical one
    std::vector<mesh::V3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1},
                               {0, 1, 1}, {0, 0, 0}, {1, 0, 0}, {1, 0, 1}};
    mesh::TriangleTree t(v, {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}});
    double dz = 0;
    REQUIRE(t.vertical_offset({0.25, 0.25, 0.8}, dz));
    CHECK(dz == Approx(-0.2));
    REQUIRE(t.vertical_offset({0.25, 0.25, 0.1}, dz));
    CHECK(dz == Approx(0.1));
    CHECK_FALSE(t.vertical_offset({0.9, 0.9, 0}, dz)); // outside the triangles
}
