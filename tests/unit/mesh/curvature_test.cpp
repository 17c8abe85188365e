#include "scanpath/mesh/curvature.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "mesh_test_util.hpp"

using namespace scanpath;
using namespace scanpath::mesh;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<std::array<double, 3>> ring(int k, double r, const std::function<double(int)>& z) {
    std::vector<std::array<double, 3>> v;
    for (int i = 0; i < k; ++i) {
        const double a = 2 * kPi * i / k;
        v.push_back({r * std::cos(a), r * std::sin(a), z(i)});
    }
    return v;
}

StarCurvature centre_curvature(const MeshData& m) {
    double angle = 0;
    std::vector<V3> nb;
    for (std::size_t i = 1; i < m.vertices.size(); ++i)
        nb.push_back(v3(m.vertices[i]));
    for (const auto& f : m.faces)
        angle += angle_between(v3(m.vertices[f[1]]) - v3(m.vertices[f[0]]),
                               v3(m.vertices[f[2]]) - v3(m.vertices[f[0]]));
    return star_curvature(v3(m.vertices[0]), nb, angle);
}

} // namespace

TEST_CASE("star_curvature: flat star has no curvature", "[mesh]") {
    const auto m = testing::fan_mesh({0, 0, 0}, ring(7, 1, [](int) { return 0.0; }));
    const auto s = centre_curvature(m);
    CHECK(std::fabs(s.k) < 1e-12);
    CHECK(s.k_plus == 0);
    CHECK(s.tac < 1e-12);
}

TEST_CASE("star_curvature: convex cone apex, K+ = K", "[mesh]") {
    // Apex at height h over a regular hexagon: face angle at apex 2·atan(sin(π/6)/√(cos²(π/6)+h²)).
    const double h = 0.8;
    const auto m = testing::fan_mesh({0, 0, h}, ring(6, 1, [](int) { return 0.0; }));
    const auto s = centre_curvature(m);
    const double half =
        std::atan(std::sin(kPi / 6) / std::sqrt(std::pow(std::cos(kPi / 6), 2) + h * h));
    const double k = 2 * kPi - 6 * 2 * half;
    CHECK(s.hull_vertex);
    CHECK(s.k == Approx(k).epsilon(1e-12));
    CHECK(s.k_plus == Approx(k).epsilon(1e-9));
    CHECK(s.k_minus == Approx(0).margin(1e-9));
    CHECK(s.tac == Approx(k).epsilon(1e-9));
    // A pit (concave) is convex from the other side: the same TAC.
    const auto pit = testing::fan_mesh({0, 0, -h}, ring(6, 1, [](int) { return 0.0; }));
    CHECK(centre_curvature(pit).tac == Approx(k).epsilon(1e-9));
}

TEST_CASE("star_curvature: saddle, v inside its star's hull", "[mesh]") {
    const auto m =
        testing::fan_mesh({0, 0, 0}, ring(6, 1, [](int i) { return i % 2 ? 0.5 : -0.5; }));
    const auto s = centre_curvature(m);
    CHECK_FALSE(s.hull_vertex);
    CHECK(s.k < 0);
    CHECK(s.k_plus == 0);
    CHECK(s.tac == Approx(-s.k));
}

TEST_CASE("star_curvature: roof ridge is developable", "[mesh]") {
    // Ridge along y through the centre: z = -|x|.
    auto rr = ring(8, 1, [](int) { return 0.0; });
    for (auto& p : rr)
        p[2] = -std::fabs(p[0]);
    const auto m = testing::fan_mesh({0, 0, 0}, rr);
    const auto s = centre_curvature(m);
    CHECK(s.k == Approx(0).margin(1e-12));
    CHECK(s.tac == Approx(0).margin(1e-9));
}

TEST_CASE("star_curvature: mixed star has K+ and K-", "[mesh]") {
    // A corner: three ring points up, the rest flat → v on the hull with a reflex part.
    const auto m =
        testing::fan_mesh({0, 0, 0}, ring(8, 1, [](int i) { return i < 3 ? -0.6 : 0.3; }));
    const auto s = centre_curvature(m);
    CHECK(s.tac >= std::fabs(s.k) - 1e-12);
    CHECK(s.k_plus >= 0);
    CHECK(s.k_minus >= 0);
    CHECK(s.k_plus - s.k_minus == Approx(s.k).margin(1e-12));
}

TEST_CASE("mesh_tac: interior vertices only; plane gives 0", "[mesh]") {
    const auto plane =
        testing::grid_mesh(6, 6, [](double x, double y) { return 0.3 * x - 0.2 * y; });
    const auto et = build_edge_table(plane);
    const auto t = mesh_tac(plane, et);
    CHECK(t.interior_vertices == 25);
    CHECK(t.total == Approx(0).margin(1e-9));
    // A bump at one interior vertex: TAC = TAC of that vertex + its neighbours'.
    auto bump = plane;
    bump.vertices[3 * 7 + 3].z += 1;
    const auto tb = mesh_tac(bump, build_edge_table(bump));
    CHECK(tb.total > 1);
    CHECK(tb.interior_vertices == 25);
}

TEST_CASE("abn_energy: angle between the normals of the two faces", "[mesh]") {
    // Two triangles folded along the x axis by angle θ.
    const double th = 0.4;
    MeshData m;
    auto add = [&](double x, double y, double z) {
        PathPoint p;
        p.x = x;
        p.y = y;
        p.z = z;
        m.vertices.push_back(p);
    };
    add(0, 0, 0);
    add(1, 0, 0);
    add(0.5, 1, 0);
    add(0.5, -std::cos(th), std::sin(th));
    m.faces = {{0, 1, 2}, {1, 0, 3}};
    m.edges.push_back({0, 1, EdgeKind::Path});
    const auto et = build_edge_table(m);
    const auto a = abn_energy(m, et);
    CHECK(a.interior_edges == 1);
    CHECK(a.total == Approx(th).epsilon(1e-12));
    CHECK(a.untagged_edges == 0);
    CHECK(a.untagged == 0);
}
