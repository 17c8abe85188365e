#include "scanpath/geom/predicates.hpp"
#include "scanpath/geom/reduce_delaunay.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

using scanpath::PathPoint;
using namespace scanpath::geom;

namespace {

PathPoint P(double x, double y, double z) {
    PathPoint p;
    p.x = x;
    p.y = y;
    p.z = z;
    return p;
}

double u01(std::mt19937_64& g) {
    return static_cast<double>(g() >> 11) * 0x1p-53;
}

} // namespace

TEST_CASE("delaunay_graph: rings are symmetric, counter-clockwise, hull flagged",
          "[geom][reduce]") {
    std::mt19937_64 g(7);
    std::vector<PathPoint> pts;
    for (int i = 0; i < 400; ++i)
        pts.push_back(P(1e6 + 10 * u01(g), 2e6 + 10 * u01(g), u01(g)));
    const DelaunayGraph d = delaunay_graph(pts);
    REQUIRE(!d.degenerate);
    std::size_t hull = 0, edges = 0;
    for (std::uint32_t v = 0; v < pts.size(); ++v) {
        REQUIRE(d.rep[v] == v);
        CHECK(d.x[v] + d.x0 == Approx(pts[v].x).margin(1e-9));
        const auto* r = d.neighbours(v);
        const std::size_t k = d.degree(v);
        REQUIRE(k >= 2);
        hull += d.hull[v];
        edges += k;
        const std::size_t pairs = d.hull[v] ? k - 1 : k;
        for (std::size_t i = 0; i < pairs; ++i) {
            const std::uint32_t a = r[i], b = r[(i + 1) % k];
            CHECK(orient2d(d.x[v], d.y[v], d.x[a], d.y[a], d.x[b], d.y[b]) > 0);
        }
        for (std::size_t i = 0; i < k; ++i) {
            const auto* ra = d.neighbours(r[i]);
            CHECK(std::count(ra, ra + d.degree(r[i]), v) == 1);
        }
    }
    // Euler for a triangulation of n points with h on the hull: E = 3n - 3 - h
    CHECK(edges / 2 == 3 * pts.size() - 3 - hull);
}

TEST_CASE("delaunay_graph: equal x-y points form one vertex with the mean z", "[geom][reduce]") {
    std::vector<PathPoint> pts{P(0, 0, 0), P(1, 0, 0),     P(0, 1, 0),
                               P(1, 1, 0), P(0.5, 0.4, 1), P(0.5, 0.4, 3)};
    const DelaunayGraph d = delaunay_graph(pts);
    REQUIRE(!d.degenerate);
    CHECK(d.rep[5] == 4);
    CHECK(d.group_size[4] == 2);
    CHECK(d.z[4] == 2);
    CHECK(d.degree(5) == 0);
    CHECK(!d.hull[4]);
    CHECK(d.degree(4) == 4);
    CHECK(d.hull[0]);
}

TEST_CASE("delaunay_graph: collinear points are degenerate", "[geom][reduce]") {
    std::vector<PathPoint> pts{P(0, 0, 0), P(1, 1, 0), P(2, 2, 5), P(3, 3, 0)};
    CHECK(delaunay_graph(pts).degenerate);
    CHECK(delaunay_graph({}).degenerate);
}
