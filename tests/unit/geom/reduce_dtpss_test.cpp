#include "scanpath/geom/reduce_delaunay.hpp"
#include "scanpath/geom/reduce_dtpss.hpp"
#include "scanpath/tri/criteria.hpp"
#include "scanpath/tri/path_triangulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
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

template <class F> std::vector<PathPoint> random_points(std::size_t n, std::uint64_t seed, F f) {
    std::mt19937_64 g(seed);
    std::vector<PathPoint> pts;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = 10 * u01(g), y = 10 * u01(g);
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

// Canonical faces (original point indices) of the Delaunay triangulation of pts[idx].
std::vector<std::array<std::uint32_t, 3>> delaunay_faces(const std::vector<PathPoint>& pts,
                                                         const std::vector<std::uint32_t>& idx) {
    std::vector<PathPoint> sub;
    for (auto i : idx)
        sub.push_back(pts[i]);
    const DelaunayGraph d = delaunay_graph(sub);
    std::vector<std::array<std::uint32_t, 3>> f;
    for (std::uint32_t v = 0; v < sub.size(); ++v) {
        const auto* r = d.neighbours(v);
        const std::size_t k = d.degree(v);
        const std::size_t pairs = d.hull[v] ? k - 1 : k;
        for (std::size_t i = 0; i < pairs; ++i) {
            std::array<std::uint32_t, 3> t{idx[v], idx[r[i]], idx[r[(i + 1) % k]]};
            if (t[0] < t[1] && t[0] < t[2])
                f.push_back(t);
        }
    }
    std::sort(f.begin(), f.end());
    return f;
}

} // namespace

TEST_CASE("star_tac: equals tri::vertex_tac on random terrains", "[geom][reduce]") {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const auto pts = random_points(300, seed, [seed](double x, double y, auto& g) {
            return seed == 1
                       ? u01(g)
                       : (seed == 2 ? std::sin(x) * std::cos(y) : 0.02 * x * x + 0.1 * u01(g));
        });
        scanpath::tri::PathTriangulator b;
        for (const auto& p : pts)
            b.add_path(std::vector<PathPoint>{p});
        scanpath::tri::TriangulationWork w;
        b.finish(&w);
        const DelaunayGraph d = delaunay_graph(pts);
        std::size_t interior = 0;
        for (std::uint32_t v = 0; v < pts.size(); ++v) {
            if (d.hull[v])
                continue;
            ++interior;
            std::vector<std::array<double, 3>> ring;
            for (std::size_t i = 0; i < d.degree(v); ++i) {
                const auto u = d.neighbours(v)[i];
                ring.push_back({d.x[u], d.y[u], d.z[u]});
            }
            const double mine = star_tac({d.x[v], d.y[v], d.z[v]}, ring.data(), ring.size());
            CHECK(mine == Approx(scanpath::tri::vertex_tac(w, v)).margin(1e-12));
            CHECK(mine >= -1e-12);
        }
        CHECK(interior > 200);
    }
}

TEST_CASE("star_tac: flat, cone and saddle stars", "[geom][reduce]") {
    std::vector<std::array<double, 3>> ring;
    for (int i = 0; i < 6; ++i) {
        const double a = i * 3.14159265358979 / 3;
        ring.push_back({std::cos(a), std::sin(a), 0.0});
    }
    CHECK(star_tac({0, 0, 0}, ring.data(), 6) == Approx(0).margin(1e-12));
    // a tilted plane is flat too
    auto tilted = ring;
    for (auto& q : tilted)
        q[2] = 0.8 * q[0] - 0.3 * q[1];
    CHECK(star_tac({0, 0, 0}, tilted.data(), 6) == Approx(0).margin(1e-12));
    // peak and pit: TAC = K (angle defect) > 0
    CHECK(star_tac({0, 0, 0.5}, ring.data(), 6) > 0.1);
    CHECK(star_tac({0, 0, -0.5}, ring.data(), 6) == Approx(star_tac({0, 0, 0.5}, ring.data(), 6)));
    // saddle: z alternating up and down
    auto saddle = ring;
    for (int i = 0; i < 6; ++i)
        saddle[i][2] = (i % 2 ? 0.5 : -0.5);
    CHECK(star_tac({0, 0, 0}, saddle.data(), 6) > 0.1);
}

TEST_CASE("select_dtpss: a plane keeps only its hull and the pinned points", "[geom][reduce]") {
    const auto pts =
        random_points(500, 5, [](double x, double y, auto&) { return 2 + 0.5 * x - y; });
    std::vector<std::uint8_t> pinned(pts.size(), 0);
    pinned[10] = pinned[20] = 1;
    DtpssStats st;
    std::vector<std::array<std::uint32_t, 3>> faces;
    const auto keep = select_dtpss(pts, pinned, 1e-6, &st, &faces);
    const DelaunayGraph d = delaunay_graph(pts);
    std::size_t hull = 0;
    for (auto h : d.hull)
        hull += h;
    CHECK(keep[10]);
    CHECK(keep[20]);
    CHECK(count(keep) == hull + 2 - (d.hull[10] ? 1 : 0) - (d.hull[20] ? 1 : 0));
    CHECK(st.max_removed_tac < 1e-6);
    CHECK(st.max_dev < 1e-9);
    CHECK(st.fallback_ears == 0);
    // the result is the Delaunay triangulation of the survivors
    std::vector<std::uint32_t> idx;
    for (std::uint32_t i = 0; i < pts.size(); ++i)
        if (keep[i])
            idx.push_back(i);
    CHECK(faces == delaunay_faces(pts, idx));
}

TEST_CASE("select_dtpss: eps 0 removes nothing; larger eps removes more", "[geom][reduce]") {
    const auto pts = random_points(600, 6, [](double x, double y, auto& g) {
        return std::sin(0.5 * x) + 0.3 * std::cos(0.7 * y) + 0.01 * u01(g);
    });
    CHECK(count(select_dtpss(pts, {}, 0.0)) == pts.size());
    std::size_t last = pts.size();
    for (double eps : {0.01, 0.05, 0.2, 1.0}) {
        DtpssStats st;
        std::vector<std::array<std::uint32_t, 3>> faces;
        const auto keep = select_dtpss(pts, {}, eps, &st, &faces);
        INFO("eps " << eps << " kept " << count(keep));
        CHECK(count(keep) <= last);
        CHECK(count(keep) + st.removed == pts.size());
        CHECK(st.max_removed_tac < eps);
        CHECK(st.fallback_ears == 0);
        last = count(keep);
        // removals kept the Delaunay triangulation of the remaining points, face for face
        std::vector<std::uint32_t> idx;
        for (std::uint32_t i = 0; i < pts.size(); ++i)
            if (keep[i])
                idx.push_back(i);
        CHECK(faces == delaunay_faces(pts, idx));
        // deterministic
        CHECK(select_dtpss(pts, {}, eps) == keep);
    }
    CHECK(last < pts.size() / 2);
}

TEST_CASE("select_dtpss: co-circular grid holes stay valid triangulations", "[geom][reduce]") {
    // an exact integer grid: every hole is co-circular, the Delaunay ears must still tile it
    std::vector<PathPoint> pts;
    for (int i = 0; i < 15; ++i)
        for (int j = 0; j < 15; ++j)
            pts.push_back(P(i, j, 0.001 * ((i * 7 + j * 3) % 5)));
    DtpssStats st;
    std::vector<std::array<std::uint32_t, 3>> faces;
    const auto keep = select_dtpss(pts, {}, 0.5, &st, &faces);
    CHECK(st.removed > 100);
    // the faces tile the square: total area 14 x 14, all counter-clockwise
    double area = 0;
    for (const auto& f : faces) {
        const auto &a = pts[f[0]], &b = pts[f[1]], &c = pts[f[2]];
        const double t = 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
        CHECK(t > 0);
        area += t;
    }
    CHECK(area == Approx(14.0 * 14.0));
    // Euler: every kept point is used, F = 2n - 2 - h
    std::vector<int> used(pts.size(), 0);
    for (const auto& f : faces)
        for (auto v : f)
            used[v] = 1;
    std::size_t n = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        CHECK(used[i] == keep[i]);
        n += keep[i];
    }
    const std::size_t h = 56; // the grid's boundary points stay (hull, incl. collinear ones)
    CHECK(faces.size() == 2 * n - 2 - h);
}
