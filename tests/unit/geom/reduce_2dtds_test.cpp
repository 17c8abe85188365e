#include "scanpath/geom/reduce_2dtds.hpp"
#include "scanpath/geom/reduce_delaunay.hpp"

#include <catch2/catch.hpp>

#include <cmath>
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

// jittered grid, z from f
template <class F> std::vector<PathPoint> grid(int nx, int ny, std::uint64_t seed, F f) {
    std::mt19937_64 g(seed);
    std::vector<PathPoint> pts;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            const double x = i + 0.3 * (u01(g) - 0.5), y = j + 0.3 * (u01(g) - 0.5);
            pts.push_back(P(x, y, f(x, y, g)));
        }
    return pts;
}

std::size_t count(const std::vector<std::uint8_t>& k) {
    std::size_t n = 0;
    for (auto v : k)
        n += v;
    return n;
}

} // namespace

TEST_CASE("select_2dtds: a tilted plane keeps its hull and one triangle", "[geom][reduce]") {
    const auto pts = grid(20, 15, 1, [](double x, double y, auto&) { return 0.3 * x - 0.7 * y; });
    Tds2Stats st;
    const auto keep = select_2dtds(pts, {}, 1e-9, &st);
    const DelaunayGraph d = delaunay_graph(pts);
    std::size_t hull = 0;
    for (auto h : d.hull)
        hull += h;
    // one slab covers the plane: the hull points (the border of the set) and the two other
    // corners of the seed triangle (unless they are hull points) stay
    CHECK(st.slabs == 1);
    CHECK(count(keep) >= hull);
    CHECK(count(keep) <= hull + 2);
    CHECK(st.removed == pts.size() - count(keep));
    CHECK(st.max_plane_distance < 1e-9);
}

TEST_CASE("select_2dtds: eps 0 on a rough surface keeps everything", "[geom][reduce]") {
    const auto pts = grid(12, 12, 2, [](double, double, auto& g) { return u01(g); });
    const auto keep = select_2dtds(pts, {}, 0.0);
    CHECK(count(keep) == pts.size());
}

TEST_CASE("select_2dtds: a roof keeps the ridge, removes the faces", "[geom][reduce]") {
    // z = -|x - 9.5|: two planes; the ridge between x = 9 and 10
    const auto pts = grid(
        20, 20, 3, [](double x, double, auto& g) { return -std::fabs(x - 9.5) + 1e-4 * u01(g); });
    std::vector<std::uint32_t> slab;
    std::vector<SlabPlane> planes;
    Tds2Stats st;
    const auto keep = select_2dtds(pts, {}, 0.01, &st, &slab, &planes);
    CHECK(st.removed > pts.size() / 2);
    // every removed point is within eps of its plane, and the planes are the roof's faces
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (keep[i])
            continue;
        REQUIRE(slab[i] < planes.size());
        const auto& pl = planes[slab[i]];
        const double dist = std::fabs((pts[i].x - pl.origin[0]) * pl.normal[0] +
                                      (pts[i].y - pl.origin[1]) * pl.normal[1] +
                                      (pts[i].z - pl.origin[2]) * pl.normal[2]);
        CHECK(dist <= 0.01 * (1 + 1e-12));
    }
    CHECK(st.max_plane_distance <= 0.01);
}

TEST_CASE("select_2dtds: pinned points stay", "[geom][reduce]") {
    const auto pts = grid(10, 10, 4, [](double x, double y, auto&) { return x + y; });
    std::vector<std::uint8_t> pinned(pts.size(), 0);
    pinned[45] = pinned[46] = pinned[54] = 1;
    const auto keep = select_2dtds(pts, pinned, 0.1);
    CHECK(keep[45]);
    CHECK(keep[46]);
    CHECK(keep[54]);
    // collinear input: everything kept
    std::vector<PathPoint> line{P(0, 0, 0), P(1, 0, 1), P(2, 0, 0)};
    CHECK(count(select_2dtds(line, {}, 10)) == 3);
}
