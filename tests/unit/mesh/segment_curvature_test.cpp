// Directional curvature (SPEC §8.1) — acceptance 3 of issue 8.
#include "scanpath/geom/directional_curvature.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "support/two_part_mesh.hpp"

using namespace scanpath;

namespace {

// Height field z = f(x, y) on a regular grid, triangles ccw from +z.
MeshData height_field(int n, double h, const std::function<double(double, double)>& f) {
    MeshData m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            PathPoint p;
            p.x = (i - n / 2) * h;
            p.y = (j - n / 2) * h;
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

double at(const MeshData& m, const std::vector<double>& K, double x, double y) {
    for (std::size_t v = 0; v < m.vertices.size(); ++v)
        if (std::abs(m.vertices[v].x - x) < 1e-9 && std::abs(m.vertices[v].y - y) < 1e-9)
            return K[v];
    FAIL("no vertex at " << x << "," << y);
    return 0;
}

} // namespace

TEST_CASE("directional_curvature: groove concave and ridge convex and plane zero",
          "[geom][segment]") {
    const auto groove = height_field(8, 0.5, [](double x, double) { return std::abs(x); });
    const auto ridge = height_field(8, 0.5, [](double x, double) { return -std::abs(x); });
    const auto plane = height_field(8, 0.5, [](double x, double y) { return 0.3 * x + 0.1 * y; });
    const auto Kg = geom::directional_curvature(groove, {0, 0, 1});
    const auto Kr = geom::directional_curvature(ridge, {0, 0, 1});
    const auto Kp = geom::directional_curvature(plane, {0, 0, 1});
    CHECK(at(groove, Kg, 0, 0) < -0.3);
    CHECK(at(ridge, Kr, 0, 0) > 0.3);
    CHECK(at(groove, Kg, 0, 0) == Approx(-at(ridge, Kr, 0, 0)));
    for (double k : Kp)
        CHECK(std::abs(k) < 1e-9);
    // Away from the crease the groove's flanks are planar: zero.
    CHECK(std::abs(at(groove, Kg, 1.5, 0)) < 1e-9);
    // Scale-free: the same shape ten times larger has the same K.
    const auto big = height_field(8, 5, [](double x, double) { return std::abs(x); });
    CHECK(at(big, geom::directional_curvature(big, {0, 0, 7}), 0, 0) ==
          Approx(at(groove, Kg, 0, 0)));
}

TEST_CASE("directional_curvature: curvature around the up axis does not count", "[geom][segment]") {
    testing::TwoPartSpec s;
    s.depth = 0;
    s.crown = 0; // a plain cylinder wall
    s.caps = false;
    s.jitter = 0;
    const auto tp = testing::make_two_part_mesh(s);
    const auto K = geom::directional_curvature(tp.mesh, {0, 0, 1});
    for (std::size_t v = 0; v < K.size(); ++v)
        if (std::abs(tp.mesh.vertices[v].z) < 5) // away from the open rims
            CHECK(std::abs(K[v]) < 1e-6);
}

TEST_CASE("directional_curvature: concave along the interface and convex on the crowns",
          "[geom][segment]") {
    testing::TwoPartSpec s;
    s.seed = GENERATE(1u, 2u);
    const auto tp = testing::make_two_part_mesh(s);
    const auto K = geom::directional_curvature(tp.mesh, {0, 0, 1});
    const double half = 0.5 * tp.wall_cell;
    double sum_i = 0, sum_c = 0, sum_f = 0;
    int n_i = 0, neg_i = 0, n_c = 0, pos_c = 0, n_f = 0;
    for (std::size_t v = 0; v < K.size(); ++v) {
        const double t = tp.vertex_t[v];
        if (std::isnan(t) || std::abs(tp.mesh.vertices[v].z) > 0.4 * s.height)
            continue;
        if (std::abs(t) < half) {
            sum_i += K[v];
            ++n_i;
            neg_i += K[v] < 0;
        } else if (std::abs(std::abs(t) - s.crown_offset) < half) {
            sum_c += K[v];
            ++n_c;
            pos_c += K[v] > 0;
        } else if (std::abs(t) > 3.5) {
            sum_f += std::abs(K[v]);
            ++n_f;
        }
    }
    INFO("interface mean " << sum_i / n_i << " (" << neg_i << "/" << n_i << " < 0), crowns mean "
                           << sum_c / n_c << " (" << pos_c << "/" << n_c << " > 0), flat |K| "
                           << sum_f / n_f);
    REQUIRE(n_i > 100);
    REQUIRE(n_c > 200);
    CHECK(sum_i / n_i < -0.2);
    CHECK(neg_i == n_i); // every vertex on the interface is concave
    CHECK(sum_c / n_c > 0.05);
    CHECK(pos_c >= 0.95 * n_c); // the crowns are convex
    CHECK(sum_f / n_f < 0.02);  // the plain wall is ~0
}

TEST_CASE("directional_curvature: skips masked and degenerate faces", "[geom][segment]") {
    auto m = height_field(2, 1, [](double x, double) { return std::abs(x); });
    m.faces.push_back({0, 0, 1});
    const auto K = geom::directional_curvature(m, {0, 0, 1});
    CHECK(std::isfinite(K[0]));
    std::vector<std::uint8_t> none(m.faces.size(), 0);
    for (double k : geom::directional_curvature(m, {0, 0, 1}, none))
        CHECK(k == 0);
}
