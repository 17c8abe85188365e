#include "scanpath/geom/predicates.hpp"
#include "scanpath/tri/path_triangulation.hpp"
#include "scanpath/tri/triangulation.hpp"

#include <catch2/catch.hpp>

#include <random>

#include "unit/tri/tri_check.hpp"
#include "unit/tri/tri_gen.hpp"

using namespace scanpath;
using namespace scanpath::tri;

namespace {

Triangulation insert_all(const std::vector<std::array<double, 2>>& p) {
    Triangulation t;
    for (const auto& q : p)
        t.add_vertex(q[0], q[1]);
    for (std::uint32_t v = 0; v < p.size(); ++v)
        t.insert(v);
    return t;
}

std::size_t real_triangles(const Triangulation& t) {
    std::size_t n = 0;
    for (std::uint32_t i = 0; i < t.triangle_slots(); ++i)
        n += !t.is_ghost(i);
    return n;
}

} // namespace

TEST_CASE("Triangulation: three points", "[tri]") {
    auto t = insert_all({{0, 0}, {1, 0}, {0, 1}});
    REQUIRE(real_triangles(t) == 1);
    REQUIRE(check_triangulation(t, true).empty());
}

TEST_CASE("Triangulation: random points are Delaunay", "[tri]") {
    const auto seed = GENERATE(range(1, 11));
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    std::vector<std::array<double, 2>> p;
    for (int i = 0; i < 500; ++i)
        p.push_back({testgen::unit(rng), testgen::unit(rng)});
    auto t = insert_all(p);
    INFO(check_triangulation(t, true));
    REQUIRE(check_triangulation(t, true).empty());
    // hull of random points: V - 1 + ... Euler is checked; count triangles = 2n - 2 - h
    std::size_t h = 0;
    for (std::uint32_t v = 0; v < p.size(); ++v)
        h += t.is_hull_vertex(v);
    REQUIRE(real_triangles(t) == 2 * p.size() - 2 - h);
}

TEST_CASE("Triangulation: grid with co-circular points, duplicates, collinear start", "[tri]") {
    std::vector<std::array<double, 2>> p;
    for (int i = 0; i < 30; ++i) // a collinear run first
        p.push_back({static_cast<double>(i), 0.0});
    for (int j = 1; j < 30; ++j)
        for (int i = 0; i < 30; ++i)
            p.push_back({static_cast<double>(i), static_cast<double>(j)});
    for (int i = 0; i < 50; ++i) // duplicates
        p.push_back({static_cast<double>(i % 30), static_cast<double>((i * 7) % 30)});
    auto t = insert_all(p);
    REQUIRE(check_triangulation(t, true).empty());
    REQUIRE(t.counters.duplicates == 50);
    REQUIRE(real_triangles(t) == 2 * 29 * 29);
    for (std::uint32_t v = 900; v < 950; ++v)
        REQUIRE(t.rep(v) < 900);
}

TEST_CASE("Triangulation: all collinear gives no triangles", "[tri]") {
    auto t = insert_all({{0, 0}, {1, 1}, {2, 2}, {3, 3}});
    REQUIRE_FALSE(t.has_triangles());
}

TEST_CASE("Triangulation: points in line order outside the hull", "[tri]") {
    // each row appended above the last: hull growth every step
    std::vector<std::array<double, 2>> p;
    for (int j = 0; j < 15; ++j)
        for (int i = 0; i < 15; ++i)
            p.push_back({i + 0.01 * j, j + 0.001 * i * i});
    auto t = insert_all(p);
    REQUIRE(check_triangulation(t, true).empty());
}

TEST_CASE("Triangulation: forcing edges keeps a valid CDT", "[tri]") {
    const auto seed = GENERATE(range(1, 21));
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    std::vector<std::array<double, 2>> p;
    for (int i = 0; i < 300; ++i)
        p.push_back({testgen::unit(rng), testgen::unit(rng)});
    auto t = insert_all(p);
    int steiner = 0;
    for (int k = 0; k < 40; ++k) {
        const auto a = static_cast<std::uint32_t>(rng() % p.size());
        const auto b = static_cast<std::uint32_t>(rng() % p.size());
        t.force_edge(a, b, 1,
                     [&](std::uint32_t, std::uint32_t, std::uint32_t, std::uint8_t, std::uint32_t,
                         std::uint32_t, std::uint8_t) { ++steiner; });
        INFO("seed " << seed << " constraint " << k);
        REQUIRE(check_triangulation(t, true).empty());
    }
    REQUIRE(static_cast<std::uint64_t>(steiner) == t.counters.steiner);
}

TEST_CASE("triangulate_paths: raster with crossing raster", "[tri]") {
    testgen::RasterSpec s;
    s.cross = true;
    s.noise = 0.3;
    s.seed = 3;
    const auto paths = testgen::raster(s);
    const auto r = triangulate_paths(paths, {SteinerZ::Weighted, true});
    REQUIRE(r.steiner > 300);
    REQUIRE(testgen::check_path_edges(paths, r, 1e-9).empty());
    for (const auto& v : r.vertices)
        REQUIRE(std::isfinite(v.z));
}

TEST_CASE("triangulate_paths: huge coordinates beside a 5e6 offset (fuzz finding)", "[tri]") {
    // fuzz_triangulate, 2026-12-20: scale 1e95 with a 5e6 offset; the edge forcing did not
    // terminate (InternalError after 2^24 steps)
    const double s = 1e95, o = 5e6;
    auto pt = [&](double x, double y, double z, bool inf) {
        PathPoint p;
        p.x = o + x * s;
        p.y = o + y * s;
        p.z = z * s;
        p.inf = inf;
        return p;
    };
    std::vector<Path> paths(2);
    paths[0].points = {pt(-1894, -11254, 12165, true)};
    paths[1].points = {pt(8660, -149, -1, true), pt(213, -26880, -8715, false),
                       pt(-256, -1, -49, false), pt(-9, 0, 0, false)};
    const auto r = triangulate_paths(paths, {});
    REQUIRE(testgen::check_path_edges(paths, r, 1e-9).empty());
}

TEST_CASE("triangulate_paths: coordinates of 1e-92 (fuzz finding)", "[tri]") {
    // fuzz_triangulate, 2026-12-20: scale 1e-96; the squares of the near-segment test
    // underflowed to 0 <= 0 and the edge forcing did not terminate
    const double s = 1e-96;
    auto pt = [&](double x, double y, double z, bool inf) {
        PathPoint p;
        p.x = x * s;
        p.y = y * s;
        p.z = z * s;
        p.inf = inf;
        return p;
    };
    std::vector<Path> paths(3);
    paths[0].points = {pt(25957, 31333, -129, true)};
    paths[1].points = {pt(-1, 3608, 25957, true)};
    paths[2].points = {pt(25957, 1280, 32634, true), pt(-1, 0, 0, false), pt(0, 4352, 4, false),
                       pt(10, 0, 0, false)};
    const auto r = triangulate_paths(paths, {});
    REQUIRE(testgen::check_path_edges(paths, r, 1e-9).empty());
}
