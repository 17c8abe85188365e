// Validity properties of the path triangulation on seeded inputs (SPEC §5, issue 5 acceptance 1):
// every path edge present (split at Steiner points / vertices on it), no overlapping or
// inverted triangle, Euler characteristic, convex hull, constrained Delaunay; determinism;
// translation invariance.
#include "scanpath/tri/path_triangulation.hpp"

#include <catch2/catch.hpp>

#include <random>

#include "unit/tri/tri_check.hpp"
#include "unit/tri/tri_gen.hpp"

using namespace scanpath;
using namespace scanpath::tri;

namespace {

TriangulationResult run_checked(const std::vector<Path>& paths, double tol = 1e-9) {
    PathTriangulator b;
    for (const auto& p : paths)
        b.add_path(p);
    TriangulationWork w;
    auto r = b.finish(&w);
    if (!r.degenerate) {
        const std::string err = check_triangulation(w.t, true);
        INFO(err);
        REQUIRE(err.empty());
    }
    const std::string perr = testgen::check_path_edges(paths, r, tol);
    INFO(perr);
    REQUIRE(perr.empty());
    // faces reference valid vertices, are canonical and sorted, no duplicates
    for (std::size_t i = 0; i < r.faces.size(); ++i) {
        const auto& f = r.faces[i];
        REQUIRE(f[0] < f[1]);
        REQUIRE(f[0] < f[2]);
        REQUIRE(f[2] < r.vertices.size());
        REQUIRE(f[1] < r.vertices.size());
        if (i)
            REQUIRE(r.faces[i - 1] < f);
    }
    // Euler for a triangulated convex polygon: V - E + F = 1 over used vertices
    if (!r.degenerate) {
        std::vector<std::array<std::uint32_t, 2>> e;
        for (const auto& f : r.faces)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t fa = f[k], fb = f[(k + 1) % 3];
                e.push_back({std::min(fa, fb), std::max(fa, fb)});
            }
        std::sort(e.begin(), e.end());
        e.erase(std::unique(e.begin(), e.end()), e.end());
        const long long euler = static_cast<long long>(r.vertices.size()) -
                                static_cast<long long>(e.size()) +
                                static_cast<long long>(r.faces.size());
        REQUIRE(euler == 1);
    }
    return r;
}

std::vector<Path> perturb(std::vector<Path> p, double eps, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    for (auto& q : p)
        for (auto& v : q.points) {
            v.x += eps * (testgen::unit(rng) - 0.5);
            v.y += eps * (testgen::unit(rng) - 0.5);
        }
    return p;
}

} // namespace

TEST_CASE("tri property: random walks (self-crossing paths)", "[property][tri]") {
    const auto seed = GENERATE(range(1u, 41u));
    const auto paths = testgen::random_walks(12, 30, seed);
    const auto r = run_checked(paths);
    REQUIRE(r.steiner > 0);
}

TEST_CASE("tri property: crossing rasters", "[property][tri]") {
    const auto seed = GENERATE(range(1u, 21u));
    testgen::RasterSpec s;
    s.lines = 12;
    s.points_per_line = 30;
    s.noise = 0.5;
    s.cross = true;
    s.angle = 0.05 * seed;
    s.seed = seed;
    const auto r = run_checked(testgen::raster(s));
    REQUIRE(r.steiner >= 100);
    for (const auto& v : r.vertices)
        if (v.steiner) {
            REQUIRE(v.z >= -1);
            REQUIRE(v.z <= 6);
        }
}

TEST_CASE("tri property: grid with co-circular points and columns through vertices",
          "[property][tri]") {
    const auto n = GENERATE(5, 9, 16);
    const auto r = run_checked(testgen::grid(n, n + 3, true));
    REQUIRE(r.faces.size() == static_cast<std::size_t>(2 * (n - 1) * (n + 2)));
    REQUIRE(r.steiner == 0); // the columns pass through existing vertices
}

TEST_CASE("tri property: duplicates and repeated paths merge", "[property][tri]") {
    const auto seed = GENERATE(range(1u, 11u));
    auto paths = testgen::random_walks(5, 20, seed);
    auto again = paths; // every path twice
    paths.insert(paths.end(), again.begin(), again.end());
    for (auto& p : paths) // and repeated consecutive points
        p.points.insert(p.points.begin() + 3, p.points[3]);
    const auto r = run_checked(paths);
    REQUIRE(r.merged >= 5 * 20 + 10);
}

TEST_CASE("tri property: collinear points and overlapping collinear paths", "[property][tri]") {
    std::vector<Path> paths;
    Path a, b, c;
    for (int i = 0; i < 20; ++i) {
        PathPoint q;
        q.x = i;
        q.y = 2 * i;
        a.points.push_back(q);
        q.x = i + 0.5; // interleaved on the same line
        q.y = 2 * i + 1;
        b.points.push_back(q);
    }
    paths.push_back(a);
    REQUIRE(run_checked(paths).degenerate);
    paths.push_back(b);
    REQUIRE(run_checked(paths).degenerate);
    for (int i = 0; i < 10; ++i) {
        PathPoint q;
        q.x = 3 * i;
        q.y = 60 - 2 * i;
        c.points.push_back(q);
    }
    paths.push_back(c);
    const auto r = run_checked(paths);
    REQUIRE_FALSE(r.degenerate);
}

TEST_CASE("tri property: near-degenerate slivers", "[property][tri]") {
    const auto seed = GENERATE(range(1u, 21u));
    // a grid perturbed far below its spacing: nearly co-circular and nearly collinear
    auto paths = perturb(testgen::grid(12, 12, true), 1e-13, seed);
    run_checked(paths, 1e-9);
    // nearly collinear rows crossing at tiny angles
    std::vector<Path> thin;
    std::mt19937_64 rng(seed);
    for (int k = 0; k < 6; ++k) {
        Path p;
        const double slope = 1e-9 * (testgen::unit(rng) - 0.5);
        for (int i = 0; i < 40; ++i) {
            PathPoint q;
            q.x = i + 0.3 * testgen::unit(rng);
            q.y = 1e-3 * k + slope * q.x + 1e-12 * (testgen::unit(rng) - 0.5);
            p.points.push_back(q);
        }
        thin.push_back(p);
    }
    run_checked(thin, 1e-6);
}

TEST_CASE("tri property: inf runs keep their end points", "[property][tri]") {
    testgen::RasterSpec s;
    s.lines = 15;
    s.points_per_line = 40;
    s.inf_below = 0.4;
    const auto paths = testgen::raster(s);
    std::size_t inf_pts = 0;
    for (const auto& p : paths)
        for (const auto& q : p.points)
            inf_pts += q.inf;
    REQUIRE(inf_pts > 50);
    const auto r = run_checked(paths);
    REQUIRE(r.dropped_inf > 0);
    std::size_t inf_edges = 0;
    for (const auto& e : r.edges)
        inf_edges += e.kind == EdgeKind::Inf;
    REQUIRE(inf_edges > 0);
}

TEST_CASE("tri property: deterministic and translation invariant", "[property][tri]") {
    const auto seed = GENERATE(range(1u, 6u));
    testgen::RasterSpec s;
    s.lines = 10;
    s.points_per_line = 25;
    s.noise = 0.5;
    s.cross = true;
    s.seed = seed;
    auto paths = testgen::raster(s);
    // coordinates on a 2^-16 grid so that a shift by 2^22 is exact
    for (auto& p : paths)
        for (auto& q : p.points) {
            q.x = std::round(q.x * 65536) / 65536;
            q.y = std::round(q.y * 65536) / 65536;
        }
    const auto a = triangulate_paths(paths);
    const auto b = triangulate_paths(paths);
    REQUIRE(a.faces == b.faces);
    auto shifted = paths;
    for (auto& p : shifted)
        for (auto& q : p.points) {
            q.x += 4194304.0;
            q.y -= 4194304.0;
        }
    const auto c = triangulate_paths(shifted);
    REQUIRE(c.faces == a.faces);
    REQUIRE(c.edges.size() == a.edges.size());
    REQUIRE(c.vertices.size() == a.vertices.size());
}
