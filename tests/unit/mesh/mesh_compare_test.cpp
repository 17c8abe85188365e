#include "scanpath/stages/mesh_compare.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "mesh_test_util.hpp"

using namespace scanpath;

namespace {
MeshData shifted(MeshData m, double dx, double dy, double dz) {
    for (auto& v : m.vertices) {
        v.x += dx;
        v.y += dy;
        v.z += dz;
    }
    return m;
}
} // namespace

TEST_CASE("compare_meshes: identical meshes give 0", "[mesh]") {
    const auto m = testing::grid_mesh(10, 5.0, [](double x, double y) { return std::sin(x) * y; });
    const auto r = compare_meshes(m, m, {});
    CHECK(r.a_to_b.max == 0);
    CHECK(r.b_to_a.max == 0);
    CHECK(r.hausdorff == 0);
    CHECK(r.a_to_b.rms == 0);
    REQUIRE(r.have_vertical);
    CHECK(r.vertical.max_abs == 0);
    CHECK(r.vertical.outside == 0);
}

TEST_CASE("compare_meshes: a plane shifted by d is at distance d", "[mesh]") {
    const auto m = testing::grid_mesh(8, 4.0, [](double x, double y) { return 0.1 * x + 0.0 * y; });
    const double d = 0.125;
    // Shift along the plane's normal by d: every distance is d.
    const double n = std::sqrt(1 + 0.01);
    const auto s = shifted(m, -0.1 * d / n, 0, d / n);
    const auto r = compare_meshes(s, m, {1, {}});
    // Samples of the shifted copy near the border project outside the plane's extent; take
    // the RMS/mean over the interior via the vertical error, and the max of both ways.
    CHECK(r.a_to_b.max == Approx(d).epsilon(1e-9));
    CHECK(r.hausdorff == Approx(d).epsilon(1e-9));
    // A pure vertical shift of a horizontal plane: everything is exactly d, vertical too.
    const auto flat = testing::grid_mesh(8, 4.0, [](double, double) { return 2.0; });
    const auto up = shifted(flat, 0, 0, d);
    const auto r2 = compare_meshes(up, flat, {2, {}});
    CHECK(r2.a_to_b.max == Approx(d).epsilon(1e-12));
    CHECK(r2.a_to_b.mean == Approx(d).epsilon(1e-12));
    CHECK(r2.a_to_b.rms == Approx(d).epsilon(1e-12));
    CHECK(r2.b_to_a.max == Approx(d).epsilon(1e-12));
    CHECK(r2.vertical.mean == Approx(d).epsilon(1e-12));
    CHECK(r2.vertical.max_abs == Approx(d).epsilon(1e-12));
    CHECK(compare_metric(r2, "hausdorff") == Approx(d));
    CHECK(compare_metric(r2, "vertical-rms") == Approx(d));
}

TEST_CASE("compare_meshes: one-sided Hausdorff differs for a partial copy", "[mesh]") {
    const auto big = testing::grid_mesh(8, 8.0, [](double, double) { return 0.0; });
    const auto small = testing::grid_mesh(4, 4.0, [](double, double) { return 0.0; });
    const auto r = compare_meshes(small, big, {});
    CHECK(r.a_to_b.max == 0);                       // small lies on big
    CHECK(r.b_to_a.max == Approx(std::sqrt(32.0))); // big's corner (8,8) to (4,4)
    CHECK(r.hausdorff == Approx(std::sqrt(32.0)));
    CHECK(r.vertical.outside == 0);
    const auto r2 = compare_meshes(big, small, {});
    CHECK(r2.vertical.outside > 0);
}

TEST_CASE("compare_meshes: mesh against a point set", "[mesh]") {
    const auto flat = testing::grid_mesh(4, 4.0, [](double, double) { return 0.0; });
    MeshData pts;
    for (double z : {0.5, -0.25}) {
        PathPoint p;
        p.x = 1.5;
        p.y = 2.5;
        p.z = z;
        pts.vertices.push_back(p);
    }
    // Points → mesh: one-sided, vertical available.
    const auto r = compare_meshes(pts, flat, {});
    CHECK_FALSE(r.have_b_to_a);
    CHECK(r.a_to_b.max == Approx(0.5));
    CHECK(r.a_to_b.n == 2);
    CHECK(r.vertical.mean == Approx(0.125));
    CHECK_THROWS(compare_metric(r, "b-to-a"));
    // Mesh → points: distances to the nearest point; no vertical.
    const auto r2 = compare_meshes(flat, pts, {});
    CHECK_FALSE(r2.have_vertical);
    CHECK(r2.a_to_b.n == 25);
}
