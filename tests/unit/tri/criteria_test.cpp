#include "scanpath/tri/criteria.hpp"

#include <catch2/catch.hpp>

#include "unit/tri/tri_check.hpp"
#include "unit/tri/tri_gen.hpp"

using namespace scanpath;
using namespace scanpath::tri;

namespace {

TriangulationWork cylinders_work(int lines, int ppl, std::uint64_t seed) {
    testgen::RasterSpec s;
    s.lines = lines;
    s.points_per_line = ppl;
    s.noise = 0.3;
    s.angle = 0.2;
    s.seed = seed;
    s.surface = testgen::cylinders;
    PathTriangulator b;
    for (const auto& p : testgen::raster(s))
        b.add_path(p);
    TriangulationWork w;
    b.finish(&w);
    return w;
}

std::size_t constrained_edges(const Triangulation& t) {
    std::size_t n = 0;
    for (std::uint32_t e = 0; e < t.halfedge_count(); ++e)
        n += t.constraint(e) != 0;
    return n;
}

} // namespace

TEST_CASE("vertex_tac: flat, cone and saddle stars", "[tri][criteria]") {
    // a hexagon around the origin, z set per case
    Triangulation t;
    t.add_vertex(0, 0);
    for (int i = 0; i < 6; ++i)
        t.add_vertex(std::cos(i * M_PI / 3), std::sin(i * M_PI / 3));
    for (std::uint32_t v = 0; v < 7; ++v)
        t.insert(v);
    TriangulationWork w;
    w.t = t;
    w.z.assign(7, 0.0);
    CHECK(vertex_tac(w, 0) == Approx(0).margin(1e-12));
    w.z[0] = -0.5; // a pit: convex vertex, TAC = K = 2π − Σθ > 0
    const double pit = vertex_tac(w, 0);
    CHECK(pit > 0.1);
    w.z[0] = 0.5; // a peak: same curvature
    CHECK(vertex_tac(w, 0) == Approx(pit));
    w.z[0] = 0;
    for (int i = 1; i <= 6; ++i) // a monkey saddle: K < 0, K+ = 0, TAC = −K
        w.z[static_cast<std::size_t>(i)] = (i % 2) ? 0.4 : -0.4;
    CHECK(vertex_tac(w, 0) > 0.05);
    CHECK(vertex_tac(w, 1) == 0); // hull vertex
}

TEST_CASE("criteria: abn and tac lower their energies on the cylinders", "[tri][criteria]") {
    auto w = cylinders_work(30, 60, 1);
    const double abn0 = abn_energy(w), tac0 = tac_energy(w);
    const std::size_t c0 = constrained_edges(w.t);
    auto wa = w;
    const auto fa = improve_abn(wa);
    CHECK(fa > 0);
    CHECK(abn_energy(wa) < abn0);
    REQUIRE(check_triangulation(wa.t, false).empty());
    CHECK(constrained_edges(wa.t) == c0); // path edges untouched
    auto wt = w;
    const auto ft = improve_tac(wt);
    CHECK(ft > 0);
    const double tac1 = tac_energy(wt);
    CHECK(tac1 < tac0);
    REQUIRE(check_triangulation(wt.t, false).empty());
    CHECK(constrained_edges(wt.t) == c0);
    // the EA starts from the TAC-greedy result and improves it, deterministically per seed
    EaOptions eo;
    eo.generations = 8;
    eo.seed = 5;
    auto e1 = wt, e2 = wt;
    const auto r1 = optimize_tac_ea(e1, eo);
    const auto r2 = optimize_tac_ea(e2, eo);
    CHECK(r1.tac_best < tac1);
    CHECK(r1.tac_best == r2.tac_best);
    std::vector<std::array<std::uint32_t, 3>> f1, f2;
    std::vector<MeshEdge> g1, g2;
    extract_mesh(e1.t, e1.out_id, f1, g1);
    extract_mesh(e2.t, e2.out_id, f2, g2);
    CHECK(f1 == f2);
    REQUIRE(check_triangulation(e1.t, false).empty());
    CHECK(constrained_edges(e1.t) == c0);
}
